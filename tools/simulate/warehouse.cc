#include "tools/simulate/warehouse.h"

#include "tools/simulate/clutter.h"
#include "tools/simulate/floor_mesh.h"
#include "tools/simulate/hall.h"
#include "tools/simulate/machines.h"
#include "tools/simulate/platforms.h"
#include "tools/simulate/racks.h"
#include "tools/simulate/random.h"

namespace scanforge::simulate {
namespace {

// One random stream per generator (random.h).
enum Stream : uint64_t {
  kFloorStream,
  kRackStream,
  kMezzanineStream,
  kClutterStream,
  kMovingStream,
  kMachineStream,
};

bool IsConvex(const Polygon& polygon) {
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d a = polygon[(i + 1) % polygon.size()] - polygon[i];
    const Eigen::Vector2d b = polygon[(i + 2) % polygon.size()] - polygon[(i + 1) % polygon.size()];
    if (a.x() * b.y() - a.y() * b.x() <= 0) return false;
  }
  return true;
}

}  // namespace

bool Warehouse::IsFloorAt(double x, double y) const {
  const Eigen::Vector2d p(x, y);
  if (!ConvexContains(hall, p)) return false;
  for (const Footprint& f : footprints) {
    if (f.solid && Bounds(f.polygon).contains(p) && ConvexContains(f.polygon, p)) return false;
  }
  return true;
}

absl::StatusOr<Warehouse> GenerateWarehouse(const WarehouseOptions& options, uint64_t seed) {
  if (absl::Status status = options.Validate(); !status.ok()) return status;
  Polygon hall = HallPolygon(options.hall);
  if (!IsConvex(hall)) {
    return absl::InvalidArgumentError(
        "hall: the corner chamfer and wall skews leave no convex outline");
  }
  // The floor mesh runs under the walls so no ray finds a gap at their foot.
  Eigen::AlignedBox2d extent = Bounds(hall);
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(2 * options.hall.wall_thickness);
  extent = Eigen::AlignedBox2d(extent.min() - margin, extent.max() + margin);
  FloorModel floor(options.floor, options.hall.length, options.hall.width, extent,
                   StreamSeed(seed, kFloorStream));
  Warehouse warehouse(options, seed, hall, std::move(floor));

  SceneBuilder scene(std::move(hall), warehouse.floor);
  scene.lowest_floor =
      AddFloorMesh(warehouse.floor, extent, options.floor.mesh_spacing, &scene.mesh);
  scene.roof_top = options.hall.height + options.hall.roof_rise + 1;
  AddShell(options.hall, &scene);

  const double length = options.hall.length, width = options.hall.width;
  Random rack_rng(StreamSeed(seed, kRackStream));
  AddRacks(options.racks, length, width, rack_rng, &scene);
  Random mezzanine_rng(StreamSeed(seed, kMezzanineStream));
  warehouse.mezzanine = AddMezzanine(options.mezzanine, length, width, mezzanine_rng, &scene);
  AddDock(options.dock, length, width, &scene);
  Random machine_rng(StreamSeed(seed, kMachineStream));
  AddMachines(options.machines, machine_rng, &scene);
  AddColumns(options.hall, &scene);
  Random clutter_rng(StreamSeed(seed, kClutterStream));
  AddClutter(options.clutter, clutter_rng, &scene);
  Random moving_rng(StreamSeed(seed, kMovingStream));
  warehouse.moving_objects = PlaceMovingObjects(options.moving, moving_rng, scene);

  warehouse.mesh = std::move(scene.mesh);
  warehouse.footprints = std::move(scene.footprints);
  return warehouse;
}

}  // namespace scanforge::simulate
