#ifndef SCANFORGE_SERVICES_COLLISION_POSE_CHECKER_H_
#define SCANFORGE_SERVICES_COLLISION_POSE_CHECKER_H_

#include <optional>
#include <vector>

#include "Eigen/Core"
#include "services/collision/corridor_index.h"
#include "services/collision/path_poses.h"
#include "services/collision/vehicle.h"

namespace scanforge {

// One collision at one pose, with a survey point as its witness.
struct CollisionEvent {
  enum class Kind { kSafetyZone, kPartObb, kPart };
  Kind kind = Kind::kPart;
  int index = 0;  // the zone (into Vehicle::zones) or the part (into Vehicle::parts)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

struct PoseResult {
  // The zone's event first, then one per part in part order: kPart where the part's hull holds a
  // point, else kPartObb where only its box does.
  std::vector<CollisionEvent> events;
  // Distance from the parts' hulls to the nearest environment point; none beyond the cap (or
  // when not computed).
  std::optional<double> clearance;
};

struct PoseCheckOptions {
  bool clearance = true;
  double clearance_cap = 1.0;
};

// The per-pose test of thesis §5.4 against one corridor's points: the segment's safety zone,
// then the OBB tree from the root, then the hull of each part whose box holds the point; every
// event is reported, not just the first. Stateless after construction: safe to share across
// threads.
class PoseChecker {
 public:
  PoseChecker(const Vehicle& vehicle, const CorridorIndex& index, PoseCheckOptions options)
      : vehicle_(vehicle), index_(index), options_(options) {}

  PoseResult Check(const VehiclePose& pose, const SafetyZone* zone) const;

 private:
  // Calls visit(world point, vehicle-frame point) for the points near `box` (vehicle frame)
  // grown by `margin`; stops when visit returns false.
  template <typename Visit>
  void ForEachNear(const VehiclePose& pose, const OrientedBox& box, double margin,
                   Visit&& visit) const;
  std::optional<double> Clearance(const VehiclePose& pose) const;

  const Vehicle& vehicle_;
  const CorridorIndex& index_;
  const PoseCheckOptions options_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_POSE_CHECKER_H_
