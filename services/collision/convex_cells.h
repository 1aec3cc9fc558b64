#ifndef SCANFORGE_SERVICES_COLLISION_CONVEX_CELLS_H_
#define SCANFORGE_SERVICES_COLLISION_CONVEX_CELLS_H_

#include "absl/container/inlined_vector.h"
#include "absl/types/span.h"
#include "services/collision/convex_hull.h"
#include "services/collision/corridor_index.h"
#include "services/collision/oriented_box.h"

namespace scanforge {

// A convex region of the world (the points p with normal·p <= offset for each of its planes)
// decided cell by cell on a CorridorIndex's grid, one row of cells (fixed y and z) at a time.
// Along a row each plane bounds the cells from one side, so the cells wholly inside the region
// and those that may touch it are each one interval of x: found per row in O(planes), their
// points one contiguous run. A cell wholly inside that holds a point answers "is a point in the
// region" without reading it; a cell that cannot touch the region is never read.
//
// Both tests are conservative: each cell is taken `kCellGuard` larger than its nominal extent
// (which covers rounding in assigning points to cells and in these formulas), so `Inside` never
// names a cell that could hold a point beyond a plane and `Touching` never leaves out one that
// could hold a point within the slack. The planes' normals must be unit vectors.
class ConvexCells {
 public:
  // Metres added to each cell on every side.
  static constexpr double kCellGuard = 1e-9;

  // Cells [first, last] of a row; empty when first > last.
  struct Cells {
    int first = 0, last = -1;
    bool empty() const { return first > last; }
  };

  ConvexCells(const CorridorIndex& index, absl::Span<const HullPlane> planes);

  // Of cells x0..x1 of row (y, z): those every point of which lies inside every plane.
  Cells Inside(int y, int z, int x0, int x1) const;
  // Of cells x0..x1 of row (y, z): those that may hold a point within `slack` metres beyond
  // the planes (normal·p <= offset + slack for each); the others hold none. And a world box
  // [lo, hi] such that a point of the row outside it is beyond a plane by more than the slack
  // (cells are coarse: near a face parallel to a wall, the wall's points share its cells; three
  // comparisons a coordinate put them by).
  struct Near {
    Cells cells;
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  };
  Near Touching(int y, int z, int x0, int x1, double slack) const;

 private:
  // One plane in cell coordinates: along the row, normal.x · cell · x <= q(y, z), where q is
  // `inside` (or `touching` + slack) less by·y + bz·z, each with the cell's worst (best) corner.
  struct Bound {
    double inside = 0, touching = 0;
    double by = 0, bz = 0;
    double least_x = 0;  // the least normal.x · t over a cell's x extent t, [-guard, cell + guard]
    double inverse_x = 0;   // 1 / (normal.x · cell); 0 when normal.x is too small to divide by
    double flat_reach = 0;  // then: the most |normal.x · cell · x| can be over the grid
    bool positive = false;  // normal.x > 0: the plane caps x from above
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // the plane itself, in the world
    double offset = 0;
  };
  absl::InlinedVector<Bound, 16> bounds_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 0;
};

// The planes of `box` (six, unit normals pointing out) in the frame where the box is given.
absl::InlinedVector<HullPlane, 6> BoxPlanes(const OrientedBox& box);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_CONVEX_CELLS_H_
