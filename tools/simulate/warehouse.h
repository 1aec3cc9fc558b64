#ifndef SCANFORGE_TOOLS_SIMULATE_WAREHOUSE_H_
#define SCANFORGE_TOOLS_SIMULATE_WAREHOUSE_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "tools/simulate/floor_model.h"
#include "tools/simulate/footprint.h"
#include "tools/simulate/moving_objects.h"
#include "tools/simulate/platforms.h"
#include "tools/simulate/triangle_mesh.h"
#include "tools/simulate/warehouse_options.h"

namespace scanforge::simulate {

// A generated scene: the static triangles with their labels, the plan-view footprints and the
// exact floor function behind them, and the moving objects kept apart because each belongs to a
// single scan. World frame: metres, z up, origin at the hall's inner south-west corner with the
// floor there at z = 0.
struct Warehouse {
  Warehouse(const WarehouseOptions& options, uint64_t seed, Polygon hall, FloorModel floor)
      : options(options), seed(seed), hall(std::move(hall)), floor(std::move(floor)) {}

  WarehouseOptions options;
  uint64_t seed;
  Polygon hall;  // interior outline, counter-clockwise
  FloorModel floor;
  TriangleMesh mesh;
  std::vector<Footprint> footprints;
  std::vector<MovingObject> moving_objects;
  std::optional<Deck> mezzanine;  // its deck, where there is one

  // The true floor surface (also under things standing on it).
  double FloorHeight(double x, double y) const { return floor.Height(x, y); }
  // Whether the slab is there: inside the walls and not under a solid footprint (a wall,
  // column, post, rack upright, stair or the dock platform).
  bool IsFloorAt(double x, double y) const;
};

// The same options and seed give the same warehouse, triangle for triangle.
absl::StatusOr<Warehouse> GenerateWarehouse(const WarehouseOptions& options, uint64_t seed);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_WAREHOUSE_H_
