#include "tools/simulate/survey.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "tools/simulate/random.h"
#include "tools/simulate/ray_scene.h"

namespace scanforge::simulate {
namespace {

// Survey-level random streams (random.h); the warehouse uses its own.
enum Stream : uint64_t {
  kYawStream = 100,
  kMovingAssignmentStream = 101,
  kTiltStream = 102,
  kRegistrationStream = 103,
  kNoiseStreamBase = 1000,  // + scan index
};

constexpr double kDegrees = M_PI / 180;

// A uniformly random direction.
Eigen::Vector3d RandomAxis(Random& rng) {
  while (true) {
    const double x = rng.Normal();
    const double y = rng.Normal();
    const double z = rng.Normal();
    const Eigen::Vector3d v(x, y, z);
    if (v.norm() > 1e-9) return v.normalized();
  }
}

// The residual tilt: up to max_deg about a horizontal axis of random direction.
Eigen::Quaterniond RandomTilt(double max_deg, Random& rng) {
  const double axis = rng.Uniform(0, 2 * M_PI);
  const double angle = rng.Uniform(0, max_deg * kDegrees);
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(angle, Eigen::Vector3d(std::cos(axis), std::sin(axis), 0)));
}

// The level pose moved by at most `max_shift` and turned by at most `max_turn_deg`.
Pose Misregister(const Pose& level, double max_shift, double max_turn_deg, Random& rng) {
  Pose out = level;
  const Eigen::Vector3d shift_axis = RandomAxis(rng);
  const double shift = rng.Uniform(0, max_shift);
  const Eigen::Vector3d turn_axis = RandomAxis(rng);
  const double turn = rng.Uniform(0, max_turn_deg * kDegrees);
  out.translation += shift * shift_axis;
  out.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(turn, turn_axis)) * level.rotation;
  return out;
}

// The moving objects present in scan `scan`, as one mesh (null when there are none).
absl::StatusOr<std::unique_ptr<RayScene>> MovingScene(RayDevice& device, const SurveyResult& survey,
                                                      int scan, int* count) {
  TriangleMesh mesh;
  *count = 0;
  for (size_t j = 0; j < survey.moving_object_scan.size(); ++j) {
    if (survey.moving_object_scan[j] != scan) continue;
    mesh.Append(survey.warehouse.moving_objects[j].mesh);
    ++*count;
  }
  if (*count == 0) return nullptr;
  return RayScene::Build(device, mesh);
}

}  // namespace

Pose Station::TruePose() const {
  Pose pose;
  pose.rotation = tilt * Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  pose.translation = origin;
  return pose;
}

absl::StatusOr<SurveyResult> SimulateSurvey(const SurveyOptions& options, ScanSink& sink) {
  const absl::Time start = absl::Now();
  if (absl::Status status = options.scanner.Validate(); !status.ok()) return status;
  for (const double step : options.station_steps_mrad) {
    if (!(step > 0)) {
      return absl::InvalidArgumentError(absl::StrCat("station step ", step, " mrad must be > 0"));
    }
  }
  if (!(options.max_registration_shift >= 0 && options.max_registration_turn_deg >= 0)) {
    return absl::InvalidArgumentError("registration error bounds must be >= 0");
  }
  absl::StatusOr<Warehouse> warehouse = GenerateWarehouse(options.scene, options.seed);
  if (!warehouse.ok()) return warehouse.status();
  absl::StatusOr<std::vector<Eigen::Vector2d>> positions =
      PlaceStations(*warehouse, options.stations, options.scanner.tripod_height);
  if (!positions.ok()) return positions.status();
  absl::StatusOr<std::vector<Eigen::Vector2d>> deck_positions =
      PlaceDeckStations(*warehouse, options.stations);
  if (!deck_positions.ok()) return deck_positions.status();
  const size_t floor_stations = positions->size();
  positions->insert(positions->end(), deck_positions->begin(), deck_positions->end());

  SurveyResult survey{std::move(*warehouse), {}, {}, {}, 0};
  // One stream per kind of draw, so turning on tilt or registration error changes nothing else.
  Random yaw_rng(StreamSeed(options.seed, kYawStream));
  Random tilt_rng(StreamSeed(options.seed, kTiltStream));
  Random registration_rng(StreamSeed(options.seed, kRegistrationStream));
  const double max_yaw = options.scanner.max_yaw_deg * kDegrees;
  for (size_t i = 0; i < positions->size(); ++i) {
    const Eigen::Vector2d& xy = (*positions)[i];
    Station station;
    station.xy = xy;
    station.floor_z = survey.warehouse.FloorHeight(xy.x(), xy.y());
    station.on_mezzanine = i >= floor_stations;
    station.base_z = station.on_mezzanine ? survey.warehouse.mezzanine->top : station.floor_z;
    station.origin = {xy.x(), xy.y(), station.base_z + options.scanner.tripod_height};
    station.yaw = yaw_rng.Uniform(-max_yaw, max_yaw);
    if (options.scanner.max_tilt_deg > 0) {
      station.tilt = RandomTilt(options.scanner.max_tilt_deg, tilt_rng);
    }
    station.step_mrad = options.station_steps_mrad.empty()
                            ? options.scanner.step_mrad
                            : options.station_steps_mrad[i % options.station_steps_mrad.size()];
    station.registered.rotation = Eigen::AngleAxisd(station.yaw, Eigen::Vector3d::UnitZ());
    station.registered.translation = station.origin;
    if (options.max_registration_shift > 0 || options.max_registration_turn_deg > 0) {
      station.registered = Misregister(station.registered, options.max_registration_shift,
                                       options.max_registration_turn_deg, registration_rng);
    }
    survey.stations.push_back(station);
  }
  survey.moving_object_scan = AssignMovingObjects(
      survey.warehouse, *positions, StreamSeed(options.seed, kMovingAssignmentStream));

  absl::StatusOr<std::unique_ptr<RayDevice>> device = RayDevice::Create(options.threads);
  if (!device.ok()) return device.status();
  absl::StatusOr<std::unique_ptr<RayScene>> scene =
      RayScene::Build(**device, survey.warehouse.mesh);
  if (!scene.ok()) return scene.status();

  const int count = static_cast<int>(survey.stations.size());
  for (int i = 0; i < count; ++i) {
    const absl::Time scan_start = absl::Now();
    const Station& station = survey.stations[i];
    int moving_count = 0;
    absl::StatusOr<std::unique_ptr<RayScene>> moving =
        MovingScene(**device, survey, i, &moving_count);
    if (!moving.ok()) return moving.status();
    ScannerOptions scanner = options.scanner;
    scanner.step_mrad = station.step_mrad;
    const ScanSimulator simulator(scanner, **scene, options.threads);

    ScanInfo info;
    info.name = absl::StrFormat("scan_%03d", i);
    info.guid = absl::StrFormat("scanforge-sim-%016x-%04d", options.seed, i);
    info.pose = station.registered;
    info.origin = station.registered.translation;
    info.fields = kFieldIntensity | kFieldRowColumn;
    info.rows = simulator.grid().rows();
    info.columns = simulator.grid().columns();
    const ScanSetup setup{station.origin, station.yaw, station.tilt.toRotationMatrix(),
                          StreamSeed(options.seed, kNoiseStreamBase + i)};
    absl::StatusOr<ScanStats> stats = simulator.Scan(setup, moving->get(), info, sink);
    if (!stats.ok()) return stats.status();
    survey.scans.push_back(*stats);
    if (options.on_scan) {
      options.on_scan({i, count, station, *stats, moving_count,
                       absl::ToDoubleSeconds(absl::Now() - scan_start)});
    }
  }
  if (absl::Status status = sink.Finish(); !status.ok()) return status;
  survey.seconds = absl::ToDoubleSeconds(absl::Now() - start);
  return survey;
}

}  // namespace scanforge::simulate
