#include "services/collision/adapter/collision_job.h"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/util/json.h"
#include "common/util/output_staging.h"
#include "services/collision/collisions_json.h"
#include "services/collision/layout_map.h"

namespace scanforge {
namespace {

// Route names become file names.
absl::Status CheckRouteName(const std::string& name) {
  if (name.empty() || name.find_first_of("/\\") != std::string::npos || name[0] == '.') {
    return absl::InvalidArgumentError(
        absl::StrCat("layout.json: path name '", name, "' is not a plain file name"));
  }
  return absl::OkStatus();
}

std::string SummaryTable(const v1::CollisionReport& report) {
  std::string csv =
      "path,vehicle,poses,poses_in_collision,first_collision_s,safety_zone_events,"
      "part_obb_events,part_events,min_clearance_m,file\n";
  const auto optional = [](bool has, double v) { return has ? absl::StrFormat("%.3f", v) : ""; };
  for (const v1::CollisionRunReport& run : report.runs()) {
    absl::StrAppend(
        &csv, run.path(), ",", run.vehicle(), ",", run.poses(), ",", run.poses_in_collision(), ",",
        optional(run.has_first_collision_s(), run.first_collision_s()), ",",
        run.safety_zone_events(), ",", run.part_obb_events(), ",", run.part_events(), ",",
        optional(run.has_min_clearance_m(), run.min_clearance_m()), ",", run.file(), "\n");
  }
  return csv;
}

v1::CollisionRunReport RunReport(const CollisionLayout::Route& route, const Vehicle& vehicle,
                                 const PathCheck& check) {
  v1::CollisionRunReport run;
  run.set_path(route.name);
  run.set_vehicle(vehicle.name);
  run.set_file(route.file);
  run.set_poses(check.summary.poses);
  run.set_poses_in_collision(check.summary.poses_in_collision);
  if (check.summary.first_collision_s) run.set_first_collision_s(*check.summary.first_collision_s);
  for (const PoseResult& result : check.results) {
    for (const CollisionEvent& event : result.events) {
      switch (event.kind) {
        case CollisionEvent::Kind::kSafetyZone:
          run.set_safety_zone_events(run.safety_zone_events() + 1);
          break;
        case CollisionEvent::Kind::kPartObb:
          run.set_part_obb_events(run.part_obb_events() + 1);
          break;
        case CollisionEvent::Kind::kPart:
          run.set_part_events(run.part_events() + 1);
          break;
      }
    }
    if (result.clearance &&
        (!run.has_min_clearance_m() || *result.clearance < run.min_clearance_m())) {
      run.set_min_clearance_m(*result.clearance);
    }
  }
  run.set_corridor_points(check.corridor_points);
  run.set_corridor_seconds(check.corridor_seconds);
  run.set_check_seconds(check.check_seconds);
  return run;
}

}  // namespace

v1::CollisionVehicleReport VehicleReport(const Vehicle& vehicle) {
  v1::CollisionVehicleReport report;
  report.set_name(vehicle.name);
  report.set_parts(static_cast<int32_t>(vehicle.parts.size()));
  report.set_safety_zones(static_cast<int32_t>(vehicle.zones.size()));
  report.set_tree_depth(vehicle.tree.depth);
  report.set_tree_rebuilt_balanced(vehicle.tree.rebuilt_balanced);
  report.set_reach_m(vehicle.reach);
  if (vehicle.mesh) {
    report.set_mesh(vehicle.mesh->mesh);
    report.set_mesh_vertices(vehicle.mesh->mesh_vertices);
    report.set_mesh_triangles(vehicle.mesh->mesh_triangles);
    report.set_hull_vertices(vehicle.mesh->hull_vertices);
    report.set_mesh_volume_m3(vehicle.mesh->mesh_volume);
    report.set_hull_volume_m3(vehicle.mesh->hull_volume);
    report.set_volume_overhead(vehicle.mesh->volume_overhead);
  }
  return report;
}

MeshLoader MeshFromParams(const v1::CollisionParams& params) {
  return [mesh = params.mesh()](const std::string& name) -> absl::StatusOr<std::string> {
    if (mesh.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("its mesh '", name, "' was not sent (params.mesh, --mesh)"));
    }
    return mesh;
  };
}

absl::StatusOr<CollisionLayout> CollisionLayoutFromParams(const v1::CollisionParams& params,
                                                          const MeshLoader& meshes,
                                                          const CollisionOptions& options) {
  CollisionLayout layout;
  const bool single = !params.vehicle().empty() || !params.path().empty();
  if (single == !params.layout().empty()) {
    return absl::InvalidArgumentError("give vehicle and path, or a layout");
  }
  if (single) {
    if (params.vehicle().empty() || params.path().empty()) {
      return absl::InvalidArgumentError("vehicle and path: both are required");
    }
    absl::StatusOr<VehicleDocument> vehicle = ParseVehicleJson(params.vehicle());
    if (!vehicle.ok()) return vehicle.status();
    absl::StatusOr<PathDocument> path = ParsePathJson(params.path());
    if (!path.ok()) return path.status();
    absl::StatusOr<Vehicle> built = LoadVehicle(*vehicle, meshes, options.decomposition);
    if (!built.ok()) return built.status();
    layout.vehicles.push_back(*std::move(built));
    layout.routes.push_back({.name = "path", .path = *std::move(path), .file = kCollisionsFile});
    return layout;
  }
  absl::StatusOr<LayoutDocument> document = ParseLayoutJson(params.layout());
  if (!document.ok()) return document.status();
  for (const VehicleDocument& vehicle : document->vehicles) {
    absl::StatusOr<Vehicle> built = LoadVehicle(vehicle, meshes, options.decomposition);
    if (!built.ok()) return built.status();
    layout.vehicles.push_back(*std::move(built));
  }
  for (const LayoutDocument::Route& route : document->routes) {
    if (absl::Status s = CheckRouteName(route.name); !s.ok()) return s;
    int vehicle = -1;
    for (size_t v = 0; v < layout.vehicles.size(); ++v) {
      if (layout.vehicles[v].name == route.vehicle) vehicle = static_cast<int>(v);
    }
    if (vehicle < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("layout.json: path '", route.name, "': no vehicle '", route.vehicle, "'"));
    }
    layout.routes.push_back({.name = route.name,
                             .vehicle = vehicle,
                             .path = route.path,
                             .file = absl::StrCat(route.name, ".", kCollisionsFile)});
  }
  return layout;
}

absl::StatusOr<v1::CollisionReport> RunCollisionJob(
    const SurveyReader& survey, const GroundDeliverables& ground, const CollisionLayout& layout,
    const CollisionOptions& options, CorridorCache& cache, const std::string& out_dir,
    const GroundMonitor& monitor) {
  const auto started = std::chrono::steady_clock::now();
  const auto progress = [&](absl::string_view phase, double fraction, const std::string& msg) {
    if (monitor.progress) monitor.progress(phase, fraction, msg);
  };
  progress("floor", 0, "");
  absl::StatusOr<FloorSurface> floor = LoadFloorSurface(ground, options.floor_resolution);
  if (!floor.ok()) return floor.status();
  v1::CollisionReport report;
  report.set_survey_id(survey.record().id());
  report.set_ground_job_id(ground.job_id);
  for (const Vehicle& vehicle : layout.vehicles) *report.add_vehicles() = VehicleReport(vehicle);
  SurveyCorridors corridors(&survey, &*floor, options.corridor, &cache);
  PathCheckOptions path_options = options.path;
  if (monitor.check_stop) path_options.check_stop = monitor.check_stop;
  std::vector<PathCheck> checks;
  for (size_t r = 0; r < layout.routes.size(); ++r) {
    const CollisionLayout::Route& route = layout.routes[r];
    const Vehicle& vehicle = layout.vehicles[route.vehicle];
    progress("check", static_cast<double>(r) / layout.routes.size(),
             absl::StrCat(route.name, " (", vehicle.name, ")"));
    absl::StatusOr<PathCheck> check =
        CheckPath(vehicle, route.path, *floor, corridors, path_options);
    if (!check.ok()) {
      return absl::Status(
          check.status().code(),
          layout.routes.size() == 1
              ? check.status().message()
              : absl::StrCat("path '", route.name, "': ", check.status().message()));
    }
    *report.add_runs() = RunReport(route, vehicle, *check);
    checks.push_back(*std::move(check));
  }
  // Only once every route checked out is the output directory made: bad input writes nothing.
  absl::StatusOr<OutputStaging> staging = OutputStaging::Create(out_dir, "collision");
  if (!staging.ok()) return staging.status();
  for (size_t r = 0; r < layout.routes.size(); ++r) {
    const CollisionLayout::Route& route = layout.routes[r];
    const std::string json = CollisionsJson(layout.vehicles[route.vehicle], checks[r]);
    if (absl::Status s = staging->Write(route.file, json); !s.ok()) return s;
  }
  progress("maps", 1, "");
  std::vector<const PathCheck*> drawn;
  for (const PathCheck& check : checks) drawn.push_back(&check);
  absl::StatusOr<std::string> png = RenderLayoutMap(*floor, drawn);
  if (!png.ok()) return png.status();
  if (absl::Status s = staging->Write(kLayoutMapFile, *png); !s.ok()) return s;
  if (absl::Status s = staging->Write(kSummaryTableFile, SummaryTable(report)); !s.ok()) return s;
  for (const std::string& file : staging->files()) report.add_files(file);
  report.add_files(kCollisionReportFile);
  report.set_seconds(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if (absl::Status s = staging->Write(kCollisionReportFile, ToReportJson(report)); !s.ok()) {
    return s;
  }
  if (absl::Status s = staging->Publish(); !s.ok()) return s;
  return report;
}

}  // namespace scanforge
