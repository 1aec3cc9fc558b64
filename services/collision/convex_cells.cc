#include "services/collision/convex_cells.h"

#include <algorithm>
#include <cmath>

namespace scanforge {
namespace {

// Along one axis, normal component n, cell `cell`, guard e: the most (least) n·t reaches over
// t in [-e, cell + e] (a cell's extent from its lower corner).
double Most(double n, double cell, double e) { return std::max(n * (cell + e), -n * e); }
double Least(double n, double cell, double e) { return std::min(n * (cell + e), -n * e); }

}  // namespace

ConvexCells::ConvexCells(const CorridorIndex& index, absl::Span<const HullPlane> planes) {
  const double c = index.cell(), e = kCellGuard;
  const Eigen::Vector3d& o = index.origin();
  for (const HullPlane& plane : planes) {
    const Eigen::Vector3d& n = plane.normal;
    // Cell (x, y, z) spans o + c·(x, y, z) + [-e, c + e]³, so n·p over it is n·o + c·n·(x, y, z)
    // plus, per axis, between Least and Most of that axis's component.
    const double base = plane.offset - n.dot(o);
    Bound b;
    b.inside = base - Most(n.x(), c, e) - Most(n.y(), c, e) - Most(n.z(), c, e);
    b.touching = base - Least(n.x(), c, e) - Least(n.y(), c, e) - Least(n.z(), c, e);
    b.by = n.y() * c;
    b.bz = n.z() * c;
    b.positive = n.x() > 0;
    // Below this a division could overflow; the term is then bounded over the whole row instead.
    if (std::abs(n.x() * c) > 1e-12) {
      b.inverse_x = 1 / (n.x() * c);
    } else {
      b.flat_reach = std::abs(n.x() * c) * index.nx();
    }
    bounds_.push_back(b);
  }
}

template <bool kInside>
ConvexCells::Cells ConvexCells::Along(int y, int z, int x0, int x1, double slack) const {
  double first = x0, last = x1;
  for (const Bound& b : bounds_) {
    // The plane holds cell x (wholly, or possibly) when normal.x · cell · x <= q.
    const double q = (kInside ? b.inside : b.touching + slack) - b.by * y - b.bz * z;
    if (b.inverse_x == 0) {
      if (kInside ? q < b.flat_reach : q < -b.flat_reach) return {};
      continue;
    }
    const double bound = q * b.inverse_x;
    if (b.positive) {
      last = std::min(last, std::floor(bound));
    } else {
      first = std::max(first, std::ceil(bound));
    }
    if (first > last) return {};
  }
  return {static_cast<int>(first), static_cast<int>(last)};
}

ConvexCells::Cells ConvexCells::Inside(int y, int z, int x0, int x1) const {
  return Along<true>(y, z, x0, x1, 0);
}

ConvexCells::Cells ConvexCells::Touching(int y, int z, int x0, int x1, double slack) const {
  return Along<false>(y, z, x0, x1, slack);
}

absl::InlinedVector<HullPlane, 6> BoxPlanes(const OrientedBox& box) {
  absl::InlinedVector<HullPlane, 6> planes;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d a = box.axes.col(axis);
    const double centre = a.dot(box.center);
    planes.push_back({a, centre + box.half[axis]});
    planes.push_back({-a, -centre + box.half[axis]});
  }
  return planes;
}

}  // namespace scanforge
