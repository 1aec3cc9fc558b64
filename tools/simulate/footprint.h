#ifndef SCANFORGE_TOOLS_SIMULATE_FOOTPRINT_H_
#define SCANFORGE_TOOLS_SIMULATE_FOOTPRINT_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "absl/types/span.h"
#include "tools/simulate/labels.h"

namespace scanforge::simulate {

// Convex polygons in the xy plane, counter-clockwise. Everything in the plan view of the scene
// (hall outline, walls, racks, boxes) is one, which keeps containment and distance exact and short.
using Polygon = std::vector<Eigen::Vector2d>;

Polygon AxisRectangle(double x0, double y0, double x1, double y1);
// A rectangle of `half_size` around `center`, turned by `yaw` (radians) about it.
Polygon Rectangle(const Eigen::Vector2d& center, const Eigen::Vector2d& half_size, double yaw);
// A regular polygon inscribed in the circle (drums, round things).
Polygon RegularPolygon(const Eigen::Vector2d& center, double radius, int sides);

bool ConvexContains(absl::Span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& p);
// Distance from p to the polygon; 0 inside.
double ConvexDistance(absl::Span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& p);
// Largest distance from p to a polygon edge measured inwards (< 0: outside): how deep p lies.
double InsetDepth(absl::Span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& p);
Eigen::AlignedBox2d Bounds(absl::Span<const Eigen::Vector2d> polygon);
// Whether some edge direction of either polygon separates them by at least `gap`: a sufficient
// test for their distance being >= gap (exact for rectangles side by side, cautious at corners).
bool Separated(absl::Span<const Eigen::Vector2d> a, absl::Span<const Eigen::Vector2d> b,
               double gap);

// The plan-view outline of something standing in the hall: what the floor-plan ground truth
// lists and what placement keeps clear of.
struct Footprint {
  Label label = Label::kUnlabelled;
  Polygon polygon;
  double z_min = 0;  // world heights the thing occupies
  double z_max = 0;
  // Built into the building and standing on the slab (walls, columns, posts, rack uprights, the
  // dock platform): there is no floor beneath. Movable things (pallets, clutter, the truck) and
  // overhead decks leave the floor surface there.
  bool solid = false;
};

// Whether `polygon`, occupying heights [z0, z1], keeps `clearance` from every footprint whose
// height range overlaps it (a box fits under a mezzanine deck, not under a column).
bool PlanIsClear(absl::Span<const Footprint> footprints, absl::Span<const Eigen::Vector2d> polygon,
                 double z0, double z1, double clearance);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_FOOTPRINT_H_
