#ifndef SCANFORGE_SERVICES_COLLISION_PATH_POSES_H_
#define SCANFORGE_SERVICES_COLLISION_PATH_POSES_H_

#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "services/collision/exchange_json.h"
#include "services/ground/floor_surface.h"

namespace scanforge {

// A vehicle's pose at one path sample (thesis §5.3.1): p_world = rotation * p_vehicle + position.
struct VehiclePose {
  int segment = 0;
  int sample = 0;  // within the segment
  double s = 0;    // path length (xy) from the path's start to this sample, metres
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

struct PoseOptions {
  double step = 0.05;             // line sampling when path.json gives no step
  double normal_baseline = 0.25;  // FloorSurface::NormalAt's baseline
};

// The xy samples of a segment: a line every `step` metres plus its end; a curve's own points.
std::vector<Eigen::Vector2d> SegmentSamples(const PathSegmentSpec& segment, double step);

// The vehicle's frame with +x along `heading` (need not be unit) projected on the plane normal
// to `up`, and +z = up.
Eigen::Matrix3d FrameOnFloor(const Eigen::Vector3d& heading, const Eigen::Vector3d& up);

// Every pose along `path` on `floor`: position (x, y, f_g(x, y)), +x towards the next sample on
// the floor (against the travel for backward segments; the last sample keeps the previous heading),
// up the floor's normal. INVALID_ARGUMENT naming the segment and sample that leaves the surveyed
// floor, or a segment whose samples do not move.
absl::StatusOr<std::vector<VehiclePose>> PathPoses(const PathDocument& path,
                                                   const FloorSurface& floor,
                                                   const PoseOptions& options);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_PATH_POSES_H_
