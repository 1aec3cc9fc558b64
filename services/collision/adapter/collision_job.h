#ifndef SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_JOB_H_
#define SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_JOB_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/survey/survey_reader.h"
#include "scanforge/v1/collision.pb.h"
#include "services/collision/collision_options.h"
#include "services/collision/corridor_sources.h"
#include "services/collision/vehicle_loader.h"
#include "services/ground/adapter/ground_deliverables.h"

namespace scanforge {

inline constexpr char kCollisionsFile[] = "collisions.json";
inline constexpr char kCollisionReportFile[] = "collision.json";
inline constexpr char kLayoutMapFile[] = "layout.png";
inline constexpr char kSummaryTableFile[] = "summary.csv";

// What a collision job checks: vehicles and the paths each drives. From --vehicle and --path
// one route (its deliverable collisions.json); from --layout one per path (<name>.collisions.json).
struct CollisionLayout {
  struct Route {
    std::string name;
    int vehicle = 0;
    PathDocument path;
    std::string file = {};  // its collisions.json
  };
  std::vector<Vehicle> vehicles;
  std::vector<Route> routes;
};

// The vehicles and routes `params` give (vehicle + path, or layout); INVALID_ARGUMENT naming the
// file and JSON path, the part, the zone or the route at fault.
absl::StatusOr<CollisionLayout> CollisionLayoutFromParams(const v1::CollisionParams& params,
                                                          const MeshLoader& meshes,
                                                          const CollisionOptions& options);

// A MeshLoader for jobs and RPCs: the mesh bytes sent in `params.mesh`.
MeshLoader MeshFromParams(const v1::CollisionParams& params);

// Checks every route against `survey` on the floor of `ground` and writes into `out_dir`, all or
// none: a collisions.json per route, layout.png, summary.csv and collision.json (the report).
absl::StatusOr<v1::CollisionReport> RunCollisionJob(
    const SurveyReader& survey, const GroundDeliverables& ground, const CollisionLayout& layout,
    const CollisionOptions& options, CorridorCache& cache, const std::string& out_dir,
    const GroundMonitor& monitor);

// The report's vehicle row (also the RPCs' view of a vehicle).
v1::CollisionVehicleReport VehicleReport(const Vehicle& vehicle);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_JOB_H_
