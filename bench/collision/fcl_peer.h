#ifndef SCANFORGE_BENCH_COLLISION_FCL_PEER_H_
#define SCANFORGE_BENCH_COLLISION_FCL_PEER_H_

#include <fcl/fcl.h>
#include <octomap/OcTree.h>

#include <memory>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/survey/survey_reader.h"
#include "services/collision/path_poses.h"
#include "services/collision/vehicle.h"

namespace scanforge {

// The peer the issue names: the points in an OctoMap octree, each point marking its voxel
// occupied (lazily, inner nodes updated once at the end: OctoMap's fastest way in).
std::shared_ptr<const octomap::OcTree> BuildOctree(const std::vector<Eigen::Vector3d>& points,
                                                   double resolution);

// OctoMap's mapping way in, as the issue timed it (10 M points, 9-10 s): each scan's points
// inside the box [lo, hi] as one cloud inserted from the scan's origin, every ray traced through
// the free voxels to its end. Returns the points inserted.
absl::StatusOr<uint64_t> BuildOctreeFromRays(const SurveyReader& survey, const Eigen::Vector3d& lo,
                                             const Eigen::Vector3d& hi, double resolution);

// FCL 0.7 as a CAD plugin would use it: one fcl::Box per part (the part's oriented box, so the
// comparison is with our part boxes, not hulls) against the fcl::OcTree of the environment.
class FclVehicle {
 public:
  FclVehicle(const Vehicle& vehicle, std::shared_ptr<const octomap::OcTree> tree);

  // Whether any part's box meets an occupied voxel at `pose`.
  bool Collides(const VehiclePose& pose);

 private:
  struct Part {
    std::unique_ptr<fcl::CollisionObjectd> object;
    fcl::Transform3d in_vehicle;  // the box's frame in the vehicle frame
  };
  std::vector<Part> parts_;
  std::unique_ptr<fcl::CollisionObjectd> environment_;
};

}  // namespace scanforge

#endif  // SCANFORGE_BENCH_COLLISION_FCL_PEER_H_
