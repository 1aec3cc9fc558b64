// Collision benchmark (bench/collision/README.md): a 10 M-point simulated warehouse and a 100 m,
// 10 k-pose serpentine path through it. Prints ours (µs a pose warm, corridor index build) beside
// FCL 0.7 boxes on an OctoMap octree of the same points (build, µs a pose, the colliding poses
// compared), then the CollisionService through the gateway (cold and warm path, streaming
// clients' latency). Prints figures; asserts nothing about them.
//
//   collision_bench [--step_mrad=2.5] [--octree_resolution=0.05] [--clients=5] [--rate=60]
//                   [--seconds=10] [--bench_dir=DIR]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "bench/collision/bench_path.h"
#include "bench/collision/bench_survey.h"
#include "bench/collision/fcl_peer.h"
#include "bench/collision/gateway_latency.h"
#include "common/util/file.h"
#include "common/util/parallel_for.h"
#include "services/collision/adapter/collision_service.h"
#include "services/collision/corridor_sources.h"
#include "services/collision/exchange_json.h"
#include "services/collision/path_check.h"
#include "services/collision/vehicle_loader.h"
#include "services/ground/adapter/ground_deliverables.h"

ABSL_FLAG(double, step_mrad, 2.5, "Scanner step of the simulated survey (2.5: ~10 M points).");
ABSL_FLAG(double, octree_resolution, 0.05, "OctoMap leaf size (m) for the FCL peer.");
ABSL_FLAG(int32_t, clients, 5, "Streaming plugin clients at once.");
ABSL_FLAG(double, rate, 60, "Poses a second each client sends.");
ABSL_FLAG(double, seconds, 10, "How long the clients stream.");
ABSL_FLAG(bool, library_only, false, "Skip the gateway's figures (profiling the library).");
ABSL_FLAG(std::string, bench_dir, "", "Where the gateway's data go (default: a temp dir).");

namespace scanforge {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool AnyPartEvent(const PoseResult& result) {
  for (const CollisionEvent& event : result.events) {
    if (event.kind != CollisionEvent::Kind::kSafetyZone) return true;
  }
  return false;
}

// The least seconds `run` takes in `times` runs (the machine is shared); a run that returns its
// own seconds is taken at its word.
template <typename Run>
double BestOf(int times, Run&& run) {
  double best = 1e9;
  for (int i = 0; i < times; ++i) {
    const auto started = Clock::now();
    if constexpr (std::is_same_v<decltype(run()), double>) {
      best = std::min(best, run());
    } else {
      run();
      best = std::min(best, SecondsSince(started));
    }
  }
  return best;
}

// FCL on the same poses and the colliding poses of both.
struct PeerComparison {
  int64_t poses = 0, ours = 0, theirs = 0, only_ours = 0, only_theirs = 0;
  double farthest = 0;  // of the poses only FCL finds: the nearest point to a part box
  double fcl_us = 0;    // a pose, best of 3, 1 thread
};

PeerComparison CompareWithFcl(const Vehicle& vehicle, const std::vector<VehiclePose>& poses,
                              const std::vector<bool>& our_hits,
                              std::shared_ptr<const octomap::OcTree> octree,
                              const CorridorIndex& points, double resolution) {
  FclVehicle fcl(vehicle, std::move(octree));
  std::vector<bool> fcl_hits(poses.size());
  PeerComparison c{.poses = static_cast<int64_t>(poses.size())};
  c.fcl_us = BestOf(3,
                    [&] {
                      for (size_t i = 0; i < poses.size(); ++i)
                        fcl_hits[i] = fcl.Collides(poses[i]);
                    }) /
             static_cast<double>(poses.size()) * 1e6;
  for (size_t i = 0; i < poses.size(); ++i) {
    const bool hit = our_hits[i];
    c.ours += hit;
    c.theirs += fcl_hits[i];
    c.only_ours += hit && !fcl_hits[i];
    if (!fcl_hits[i] || hit) continue;
    ++c.only_theirs;
    const VehiclePose& pose = poses[i];
    double nearest = 1e9;
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(vehicle.reach + resolution * 2);
    points.ForEachInBox(pose.position - reach, pose.position + reach, [&](const auto& p) {
      const Eigen::Vector3d local = pose.rotation.transpose() * (p - pose.position);
      for (const VehiclePart& part : vehicle.parts) {
        nearest = std::min(nearest, part.box.Distance(local));
      }
      return true;
    });
    c.farthest = std::max(c.farthest, nearest);
  }
  return c;
}

void PrintComparison(const char* what, const PeerComparison& c, double resolution) {
  std::printf("%s: FCL 0.7 box per part on fcl::OcTree: %.3f us/pose (best of 3, 1 thread)\n", what,
              c.fcl_us);
  std::printf(
      "%s: colliding poses (part box or hull) of %lld: ours %lld, FCL %lld; only ours %lld, "
      "only FCL %lld (their nearest point at most %.1f mm from a box; voxel diagonal %.1f mm)\n",
      what, static_cast<long long>(c.poses), static_cast<long long>(c.ours),
      static_cast<long long>(c.theirs), static_cast<long long>(c.only_ours),
      static_cast<long long>(c.only_theirs), c.farthest * 1e3, resolution * std::sqrt(3.0) * 1e3);
}

int Run() {
  std::string dir = absl::GetFlag(FLAGS_bench_dir);
  if (dir.empty()) dir = (std::filesystem::temp_directory_path() / "collision_bench").string();
  std::filesystem::remove_all(dir);
  auto survey = MakeBenchSurvey(dir + "/data", absl::GetFlag(FLAGS_step_mrad), 2);
  if (!survey.ok()) {
    std::fprintf(stderr, "survey: %s\n", survey.status().ToString().c_str());
    return 1;
  }
  std::printf(
      "scene: 16 x 12 m warehouse, %.1f mrad, %lld points (simulated %.1f s, ground job "
      "%.1f s)\n",
      absl::GetFlag(FLAGS_step_mrad), static_cast<long long>((*survey)->points),
      (*survey)->simulate_seconds, (*survey)->ground_seconds);
  absl::StatusOr<std::string> vehicle_json = ReadFileToString(
      absl::StrCat(SCANFORGE_SOURCE_DIR, "/examples/cad_plugin/vehicle.json"), "vehicle.json");
  if (!vehicle_json.ok()) return 1;
  absl::StatusOr<SurveyReader> reader =
      SurveyReader::Open((*survey)->gateway->store(), (*survey)->survey_id);
  if (!reader.ok()) return 1;
  absl::StatusOr<std::optional<GroundDeliverables>> ground = FetchLatestGroundDeliverables(
      *(*survey)->gateway->store(), (*survey)->survey_id, dir + "/ground");
  if (!ground.ok() || !ground->has_value()) return 1;
  absl::StatusOr<FloorSurface> floor = LoadFloorSurface(**ground, 0.05);
  if (!floor.ok()) return 1;
  {
    const GridFrame& f = floor->frame();
    int64_t with_height = 0;
    for (float z : floor->grid().values()) with_height += std::isfinite(z);
    std::printf(
        "f_g of ground job %s: %d x %d cells of %.3f m from (%.3f, %.3f), %lld with a "
        "height\n",
        (*ground)->job_id.c_str(), f.width, f.height, f.resolution, f.origin_x, f.origin_y,
        static_cast<long long>(with_height));
  }
  // 100 m at 0.01 m: the 10 k poses.
  absl::StatusOr<std::string> serpentine = SerpentinePath(*floor, 100, 0.01);
  if (!serpentine.ok()) {
    std::fprintf(stderr, "path: %s\n", serpentine.status().ToString().c_str());
    return 1;
  }
  const std::string& path_json = *serpentine;
  std::printf("path: %s\n", path_json.c_str());

  // Through the gateway first, while the process's corridor cache is still cold.
  const std::string target = absl::StrCat("127.0.0.1:", (*survey)->gateway->port());
  v1::CollisionParams params;
  params.set_survey_id((*survey)->survey_id);
  params.set_vehicle(*vehicle_json);
  params.set_path(path_json);
  const bool through_gateway = !absl::GetFlag(FLAGS_library_only);
  if (through_gateway) {
    int64_t answered = 0;
    absl::StatusOr<double> cold = TimeCheckPath(target, params, &answered);
    // Warm: the best of three (the machine is shared), each call on a channel of its own.
    absl::StatusOr<double> warm = 1e9;
    for (int call = 0; call < 3 && cold.ok() && warm.ok(); ++call) {
      absl::StatusOr<double> again = TimeCheckPath(target, params, &answered);
      warm = again.ok() ? absl::StatusOr<double>(std::min(*warm, *again)) : again;
    }
    if (!cold.ok() || !warm.ok()) {
      std::fprintf(stderr, "CheckPath through the gateway: %s\n",
                   (cold.ok() ? warm.status() : cold.status()).ToString().c_str());
      return 1;
    }
    std::printf(
        "gateway CheckPath, 100 m path, %lld poses (clearances on): cold %.3f s, warm "
        "%.1f ms (best of 3)\n",
        static_cast<long long>(answered), *cold, *warm * 1e3);
  }

  absl::StatusOr<VehicleDocument> document = ParseVehicleJson(*vehicle_json);
  absl::StatusOr<PathDocument> path = ParsePathJson(path_json);
  if (!document.ok() || !path.ok()) return 1;
  absl::StatusOr<Vehicle> vehicle = LoadVehicle(*document, MeshLoader(), {});
  if (!vehicle.ok()) return 1;

  // Streaming plugins over the region of the path, warmed first as a plugin would.
  v1::CheckPosesSetup setup;
  *setup.mutable_params() = params;
  setup.mutable_params()->clear_path();
  std::vector<v1::FloorPose> floor_poses;
  PathCheckOptions options;
  options.check.clearance = false;
  CorridorCache cache(size_t{1} << 30);
  SurveyCorridors corridors(&*reader, &*floor, CorridorOptions(), &cache);
  absl::StatusOr<PathCheck> first = CheckPath(*vehicle, *path, *floor, corridors, options);
  if (!first.ok()) {
    std::fprintf(stderr, "CheckPath in the library: %s\n", first.status().ToString().c_str());
    return 1;
  }
  // The region: the path's bounding box, a centimetre wider.
  Eigen::Vector2d lo = first->poses.front().position.head<2>(), hi = lo;
  for (const VehiclePose& pose : first->poses) {
    lo = lo.cwiseMin(pose.position.head<2>());
    hi = hi.cwiseMax(pose.position.head<2>());
  }
  setup.mutable_region()->set_min_x(lo.x() - 0.01);
  setup.mutable_region()->set_min_y(lo.y() - 0.01);
  setup.mutable_region()->set_max_x(hi.x() + 0.01);
  setup.mutable_region()->set_max_y(hi.y() + 0.01);
  for (const VehiclePose& pose : first->poses) {
    v1::FloorPose p;
    p.set_x(pose.position.x());
    p.set_y(pose.position.y());
    p.set_heading_rad(std::atan2(pose.rotation(1, 0), pose.rotation(0, 0)));
    floor_poses.push_back(p);
  }
  if (through_gateway) {
    absl::StatusOr<StreamLatency> streams =
        StreamClients(target, setup, floor_poses, absl::GetFlag(FLAGS_clients),
                      absl::GetFlag(FLAGS_rate), absl::GetFlag(FLAGS_seconds));
    if (!streams.ok()) {
      std::fprintf(stderr, "streams: %s\n", streams.status().ToString().c_str());
      return 1;
    }
    std::printf(
        "%d CheckPoses clients x %.0f poses/s x %.0f s: %lld poses, latency p50 %.2f ms, "
        "p99 %.2f ms, max %.2f ms\n",
        absl::GetFlag(FLAGS_clients), absl::GetFlag(FLAGS_rate), absl::GetFlag(FLAGS_seconds),
        static_cast<long long>(streams->poses), streams->p50_ms, streams->p99_ms, streams->max_ms);
  }

  // Ours in the library, one thread: the first run read the tiles and built the corridors.
  const double poses = static_cast<double>(first->poses.size());
  std::printf(
      "ours: %zu poses, corridors %.3f s cold (tiles read, filtered, indexed; %lld "
      "points)\n",
      first->poses.size(), first->corridor_seconds, static_cast<long long>(first->corridor_points));
  for (bool clearance : {false, true}) {
    options.check.clearance = clearance;
    double best = 1e9;
    for (int run = 0; run < 3; ++run) {
      absl::StatusOr<PathCheck> again = CheckPath(*vehicle, *path, *floor, corridors, options);
      if (!again.ok()) return 1;
      best = std::min(best, again->check_seconds);
    }
    std::printf("ours warm%s: %.3f us/pose (best of 3, 1 thread)\n",
                clearance ? " with clearances" : "", best / poses * 1e6);
  }

  // The same points for both indexes: the environment the whole path can touch.
  const CorridorBounds whole =
      SegmentCorridor(first->poses, 0, first->poses.size(), *vehicle, options.check);
  absl::StatusOr<std::shared_ptr<const CorridorIndex>> environment = corridors.Corridor(whole);
  if (!environment.ok()) return 1;
  const std::vector<Eigen::Vector3d>& points = (*environment)->points();
  const double cell = CorridorOptions().index_cell;
  // Timed from points already in memory (as the octree is).
  const double one_thread = BestOf(3, [&] { CorridorIndex::Build(points, cell); });
  // As the service builds a corridor: its builder filled from the tiles' points (here 8 parts)
  // on 2 threads, on the grid of the points' box (the corridor's, in the service).
  Eigen::Vector3d box_lo = points[0], box_hi = points[0];
  for (const Eigen::Vector3d& p : points) {
    box_lo = box_lo.cwiseMin(p);
    box_hi = box_hi.cwiseMax(p);
  }
  const double two_threads = BestOf(3, [&] {
    CorridorIndex::Builder builder(box_lo, box_hi, cell, 8);
    ParallelFor(8, 2, [&](size_t part) {
      for (size_t i = part * points.size() / 8; i < (part + 1) * points.size() / 8; ++i) {
        builder.Add(part, points[i]);
      }
      return absl::OkStatus();
    }).IgnoreError();
    builder.Finish(2);
  });
  const double resolution = absl::GetFlag(FLAGS_octree_resolution);
  std::shared_ptr<const octomap::OcTree> octree;
  const double octree_seconds = BestOf(3, [&] { octree = BuildOctree(points, resolution); });
  std::printf(
      "index of %zu environment points (best of 3): ours (%.2f m cells) %.3f s on 1 thread, "
      "%.3f s on 2; octomap::OcTree (%.2f m) %.3f s: %.1fx, %.1fx\n",
      points.size(), cell, one_thread, two_threads, resolution, octree_seconds,
      octree_seconds / one_thread, octree_seconds / two_threads);
  {
    // The octree as a mapping user builds it: the survey's points in the same box, scan by scan
    // from each origin (one run: it takes seconds). Compared per point, since the box holds the
    // floor too, which the environment leaves out.
    const auto start = std::chrono::steady_clock::now();
    absl::StatusOr<uint64_t> rays = BuildOctreeFromRays(*reader, box_lo, box_hi, resolution);
    if (!rays.ok()) return 1;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double theirs = seconds / static_cast<double>(*rays) * 1e6;
    const double ours = two_threads / static_cast<double>(points.size()) * 1e6;
    std::printf(
        "octomap::OcTree (%.2f m) by insertPointCloud from each scan's origin: %llu points of the "
        "box in %.3f s (%.3f us a point; ours %.3f on 2 threads): %.1fx\n",
        resolution, static_cast<unsigned long long>(*rays), seconds, theirs, ours, theirs / ours);
  }

  std::vector<bool> our_hits(first->poses.size());
  for (size_t i = 0; i < first->poses.size(); ++i) our_hits[i] = AnyPartEvent(first->results[i]);
  PrintComparison(
      "serpentine",
      CompareWithFcl(*vehicle, first->poses, our_hits, octree, **environment, resolution),
      resolution);

  // Poses over the whole floor, many of them free, against the whole survey's environment.
  const std::vector<VehiclePose> grid = FloorGridPoses(*floor, 0.25, 4);
  absl::StatusOr<std::shared_ptr<const CorridorIndex>> hall =
      corridors.Corridor(SegmentCorridor(grid, 0, grid.size(), *vehicle, options.check));
  if (!hall.ok()) return 1;
  const PoseChecker checker(*vehicle, **hall, {.clearance = false});
  std::vector<bool> grid_hits(grid.size());
  const double grid_seconds = BestOf(3, [&] {
    for (size_t i = 0; i < grid.size(); ++i) {
      grid_hits[i] = AnyPartEvent(checker.Check(grid[i], nullptr));
    }
  });
  std::printf("floor grid (0.25 m, 4 headings): %zu poses, ours %.3f us/pose (1 thread)\n",
              grid.size(), grid_seconds / static_cast<double>(grid.size()) * 1e6);
  PrintComparison("floor grid",
                  CompareWithFcl(*vehicle, grid, grid_hits,
                                 BuildOctree((*hall)->points(), resolution), **hall, resolution),
                  resolution);
  survey->reset();
  std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace
}  // namespace scanforge

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  return scanforge::Run();
}
