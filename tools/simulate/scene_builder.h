#ifndef SCANFORGE_TOOLS_SIMULATE_SCENE_BUILDER_H_
#define SCANFORGE_TOOLS_SIMULATE_SCENE_BUILDER_H_

#include <utility>
#include <vector>

#include "tools/simulate/floor_model.h"
#include "tools/simulate/footprint.h"
#include "tools/simulate/triangle_mesh.h"

namespace scanforge::simulate {

// The warehouse under construction, with the plan-view questions every generator asks before it
// puts something down: is it inside the hall, does it stay clear of what is already there, how
// high is the floor under it.
struct SceneBuilder {
  SceneBuilder(Polygon hall_polygon, const FloorModel& floor_model)
      : hall(std::move(hall_polygon)), floor(floor_model) {}

  Polygon hall;  // interior outline, counter-clockwise
  const FloorModel& floor;
  double lowest_floor = 0;  // lowest floor-mesh vertex, where walls and columns reach down to
  double roof_top = 0;      // above the highest ceiling point, where they reach up to
  TriangleMesh mesh;
  std::vector<Footprint> footprints;

  // The lowest floor height under the polygon's corners and centre: where a flat-bottomed object
  // standing there sits (it sinks into the higher side, which the floor then hides).
  double FloorUnder(const Polygon& polygon) const;
  // The highest, where a levelled structure (a rack's lowest beam) has to clear.
  double FloorOver(const Polygon& polygon) const;
  // Whether the polygon lies inside the hall, at least `margin` from the walls.
  bool InsideHall(const Polygon& polygon, double margin) const;
  // Whether it fits: inside the hall by `margin` and clear of existing footprints by `clearance`.
  bool Fits(const Polygon& polygon, double z0, double z1, double margin, double clearance) const;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SCENE_BUILDER_H_
