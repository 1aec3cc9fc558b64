#include "tools/simulate/survey.h"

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
  kNoiseStreamBase = 1000,  // + scan index
};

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

absl::StatusOr<SurveyResult> SimulateSurvey(const SurveyOptions& options, ScanSink& sink) {
  const absl::Time start = absl::Now();
  if (absl::Status status = options.scanner.Validate(); !status.ok()) return status;
  absl::StatusOr<Warehouse> warehouse = GenerateWarehouse(options.scene, options.seed);
  if (!warehouse.ok()) return warehouse.status();
  absl::StatusOr<std::vector<Eigen::Vector2d>> positions =
      PlaceStations(*warehouse, options.stations, options.scanner.tripod_height);
  if (!positions.ok()) return positions.status();

  SurveyResult survey{std::move(*warehouse), {}, {}, {}, 0};
  Random yaw_rng(StreamSeed(options.seed, kYawStream));
  const double max_yaw = options.scanner.max_yaw_deg * M_PI / 180;
  for (const Eigen::Vector2d& xy : *positions) {
    Station station;
    station.xy = xy;
    station.floor_z = survey.warehouse.FloorHeight(xy.x(), xy.y());
    station.origin = {xy.x(), xy.y(), station.floor_z + options.scanner.tripod_height};
    station.yaw = yaw_rng.Uniform(-max_yaw, max_yaw);
    survey.stations.push_back(station);
  }
  survey.moving_object_scan = AssignMovingObjects(
      survey.warehouse, *positions, StreamSeed(options.seed, kMovingAssignmentStream));

  absl::StatusOr<std::unique_ptr<RayDevice>> device = RayDevice::Create(options.threads);
  if (!device.ok()) return device.status();
  absl::StatusOr<std::unique_ptr<RayScene>> scene =
      RayScene::Build(**device, survey.warehouse.mesh);
  if (!scene.ok()) return scene.status();
  const ScanSimulator simulator(options.scanner, **scene, options.threads);

  const int count = static_cast<int>(survey.stations.size());
  for (int i = 0; i < count; ++i) {
    const absl::Time scan_start = absl::Now();
    const Station& station = survey.stations[i];
    int moving_count = 0;
    absl::StatusOr<std::unique_ptr<RayScene>> moving =
        MovingScene(**device, survey, i, &moving_count);
    if (!moving.ok()) return moving.status();

    ScanInfo info;
    info.name = absl::StrFormat("scan_%03d", i);
    info.guid = absl::StrFormat("scanforge-sim-%016x-%04d", options.seed, i);
    info.pose.rotation = Eigen::AngleAxisd(station.yaw, Eigen::Vector3d::UnitZ());
    info.pose.translation = station.origin;
    info.origin = station.origin;
    info.fields = kFieldIntensity | kFieldRowColumn;
    info.rows = simulator.grid().rows();
    info.columns = simulator.grid().columns();
    const ScanSetup setup{station.origin, station.yaw,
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
