#ifndef SCANFORGE_SERVICES_COLLISION_POSE_CHECKER_H_
#define SCANFORGE_SERVICES_COLLISION_POSE_CHECKER_H_

#include <optional>
#include <vector>

#include "Eigen/Core"
#include "absl/container/inlined_vector.h"
#include "services/collision/convex_cells.h"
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
  // Held inline (a pose has a zone's event and one per part, rarely more than three): a path's
  // results are made and copied per pose, and a heap allocation each showed in the profile.
  absl::InlinedVector<CollisionEvent, 3> events;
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
// event is reported, not just the first. Whole cells of the index are decided first where they
// can be (convex_cells.h): a cell wholly inside a box or hull that holds a point is a hit without
// reading it, and cells wholly outside are never read. Stateless after construction: safe to
// share across threads.
class PoseChecker {
 public:
  PoseChecker(const Vehicle& vehicle, const CorridorIndex& index, PoseCheckOptions options);

  PoseResult Check(const VehiclePose& pose, const SafetyZone* zone) const;

 private:
  // Calls visit(world point) for the points of `cells` in the cells that may hold a point within
  // `*slack` beyond `region`'s planes; stops when visit returns false. visit may lower *slack
  // as it goes.
  template <typename Visit>
  void ForEachNear(const CorridorIndex::CellBox& cells, const ConvexCells& region,
                   const double* slack, Visit&& visit) const;
  // The first environment point `box` (vehicle frame) holds at `pose`; null when none.
  const Eigen::Vector3d* FirstInBox(const VehiclePose& pose, const OrientedBox& box) const;
  // Part `part` at `pose`: a point its hull holds into *in_hull, else the first point its box
  // holds into *in_box (each left null when there is none).
  void CheckPart(const VehiclePose& pose, int part, const Eigen::Vector3d** in_hull,
                 const Eigen::Vector3d** in_box) const;
  std::optional<double> Clearance(const VehiclePose& pose) const;

  const Vehicle& vehicle_;
  const CorridorIndex& index_;
  const PoseCheckOptions options_;
  // Per part, its hull's planes with the coplanar triangles' repeats dropped (vehicle frame).
  std::vector<std::vector<HullPlane>> hull_planes_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_POSE_CHECKER_H_
