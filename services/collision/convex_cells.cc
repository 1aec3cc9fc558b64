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

ConvexCells::ConvexCells(const CorridorIndex& index, absl::Span<const HullPlane> planes)
    : origin_(index.origin()), cell_(index.cell()) {
  const double c = index.cell(), e = kCellGuard;
  const Eigen::Vector3d& o = index.origin();
  for (const HullPlane& plane : planes) {
    const Eigen::Vector3d& n = plane.normal;
    // Cell (x, y, z) spans o + c·(x, y, z) + [-e, c + e]³, so n·p over it is n·o + c·n·(x, y, z)
    // plus, per axis, between Least and Most of that axis's component.
    const double base = plane.offset - n.dot(o);
    Bound b;
    b.inside = base - Most(n.x(), c, e) - Most(n.y(), c, e) - Most(n.z(), c, e);
    b.least_x = Least(n.x(), c, e);
    b.touching = base - b.least_x - Least(n.y(), c, e) - Least(n.z(), c, e);
    b.by = n.y() * c;
    b.bz = n.z() * c;
    b.positive = n.x() > 0;
    b.normal = n;
    b.offset = plane.offset;
    // Below this a division could overflow; the term is then bounded over the whole row instead.
    if (std::abs(n.x() * c) > 1e-12) {
      b.inverse_x = 1 / (n.x() * c);
    } else {
      b.flat_reach = std::abs(n.x() * c) * index.nx();
    }
    bounds_.push_back(b);
  }
}

ConvexCells::Cells ConvexCells::Inside(int y, int z, int x0, int x1) const {
  double first = x0, last = x1;
  for (const Bound& b : bounds_) {
    // The plane holds cell x wholly when normal.x · cell · x <= q.
    const double q = b.inside - b.by * y - b.bz * z;
    if (b.inverse_x == 0) {
      if (q < b.flat_reach) return {};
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

ConvexCells::Near ConvexCells::Touching(int y, int z, int x0, int x1, double slack) const {
  // In cell units along the row: a cell x may touch while normal.x · cell · x <= q, a point
  // at u = (x - origin.x) / cell while normal.x · cell · u <= q + least_x.
  double first = x0, last = x1;
  double u_lo = x0, u_hi = x1 + 1;
  for (const Bound& b : bounds_) {
    const double q = b.touching + slack - b.by * y - b.bz * z;
    if (b.inverse_x == 0) {
      if (q < -b.flat_reach) return {};
      continue;
    }
    const double bound = q * b.inverse_x, point_bound = (q + b.least_x) * b.inverse_x;
    if (b.positive) {
      last = std::min(last, std::floor(bound));
      u_hi = std::min(u_hi, point_bound);
    } else {
      first = std::max(first, std::ceil(bound));
      u_lo = std::max(u_lo, point_bound);
    }
    if (first > last) return {};
  }
  Near near{.cells = {static_cast<int>(first), static_cast<int>(last)}};
  // The row's box: x as found, y and z its cells' extents, each cut by every plane over the
  // rest of the box (a linear bound: its least at a corner).
  near.lo = origin_ + Eigen::Vector3d(u_lo, y, z) * cell_ - Eigen::Vector3d::Constant(kCellGuard);
  near.hi =
      origin_ + Eigen::Vector3d(u_hi, y + 1, z + 1) * cell_ + Eigen::Vector3d::Constant(kCellGuard);
  for (int axis = 1; axis < 3; ++axis) {
    for (const Bound& b : bounds_) {
      const double n = b.normal[axis];
      if (std::abs(n) < 1e-9) continue;  // bounds nothing worth the division
      double rest = 0;                   // the least of the other two coordinates' terms
      for (int other = 0; other < 3; ++other) {
        if (other == axis) continue;
        rest += std::min(b.normal[other] * near.lo[other], b.normal[other] * near.hi[other]);
      }
      const double bound = (b.offset + slack - rest) / n;
      if (n > 0) {
        near.hi[axis] = std::min(near.hi[axis], bound + kCellGuard);
      } else {
        near.lo[axis] = std::max(near.lo[axis], bound - kCellGuard);
      }
    }
  }
  return near;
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
