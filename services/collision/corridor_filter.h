#ifndef SCANFORGE_SERVICES_COLLISION_CORRIDOR_FILTER_H_
#define SCANFORGE_SERVICES_COLLISION_CORRIDOR_FILTER_H_

#include <vector>

#include "Eigen/Core"
#include "common/points/point_block.h"
#include "services/collision/environment.h"
#include "services/ground/floor_surface.h"

namespace scanforge {

// Which survey points go into one corridor: those in its bounds that pass EnvironmentFilter on
// f_g. f_g is interpolated from the grid's heights, so it lies between their least and greatest
// everywhere (and the fallback stands in where it has none): a point above the greatest plus
// the margin passes, one at or below the least plus the margin fails, and only the points
// between (the floor's own, mostly) pay for FloorSurface::HeightAt.
class CorridorFilter {
 public:
  CorridorFilter(const FloorSurface& floor, const CorridorBounds& bounds, double floor_margin);

  // Calls keep(p) for each point p of `block` the corridor keeps, in order.
  template <typename Keep>
  void Select(const PointBlock& block, Keep&& keep) const {
    for (size_t i = 0; i < block.size(); ++i) {
      const Eigen::Vector3d p(block.x[i], block.y[i], block.z[i]);
      if (p.x() < bounds_.min.x() || p.x() > bounds_.max.x() || p.y() < bounds_.min.y() ||
          p.y() > bounds_.max.y() || p.z() > bounds_.max_z) {
        continue;
      }
      if (EnvironmentFilter(p, passes_above_, floor_margin_) ||
          (EnvironmentFilter(p, fails_below_, floor_margin_) && AboveFloor(p))) {
        keep(p);
      }
    }
  }

  // A box that holds every point Select keeps, known before any is read (an index's grid).
  void Box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const;

 private:
  // EnvironmentFilter on f_g at p.
  bool AboveFloor(const Eigen::Vector3d& p) const;

  const FloorSurface& floor_;
  const CorridorBounds bounds_;
  const double floor_margin_;
  // EnvironmentFilter decided by the heights' range: true above `passes_above_`, false at or
  // below `fails_below_`.
  double passes_above_ = 0, fails_below_ = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_CORRIDOR_FILTER_H_
