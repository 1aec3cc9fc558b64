#ifndef SCANFORGE_SERVICES_COLLISION_ENVIRONMENT_H_
#define SCANFORGE_SERVICES_COLLISION_ENVIRONMENT_H_

#include <memory>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "services/collision/corridor_index.h"

namespace scanforge {

// Whether a survey point is part of the environment a vehicle can hit (issue #11): not the floor
// nor anything within `floor_margin` above f_g at its (x, y). `floor_height` is f_g there. The
// one place that decides it: the per-point flags (moving objects, cleaned points) join here.
inline bool EnvironmentFilter(const Eigen::Vector3d& point, double floor_height,
                              double floor_margin) {
  return point.z() > floor_height + floor_margin;
}

// The neighbourhood of a path segment (thesis 5.7): the xy box of its samples grown by δ, and
// heights up to the highest sample's floor plus δ (δ: how far the vehicle reaches from its
// reference point, so no point the vehicle can touch at any sample lies outside).
struct CorridorBounds {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  double max_z = 0;
  // f_g for points where the ground grid has no height (walls beyond the floor's outline): the
  // lowest sample's floor, which keeps every point the vehicle could reach.
  double fallback_floor = 0;

  // The same bounds widened outwards to whole multiples of `quantum` metres, so nearby corridors
  // (a path dragged a little) share one cached index.
  CorridorBounds Quantized(double quantum) const;
};

// Where a path check gets the indexed environment of a corridor: the survey's tiles (cached per
// survey and corridor; survey_environment.h), or points given directly in tests and benches.
class CorridorSource {
 public:
  virtual ~CorridorSource() = default;
  virtual absl::StatusOr<std::shared_ptr<const CorridorIndex>> Corridor(
      const CorridorBounds& bounds) = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_ENVIRONMENT_H_
