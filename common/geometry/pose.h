#ifndef SCANFORGE_COMMON_GEOMETRY_POSE_H_
#define SCANFORGE_COMMON_GEOMETRY_POSE_H_

#include <Eigen/Geometry>

namespace scanforge {

// A rigid transform from a scan's own frame to the world frame (metres, z up).
struct Pose {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d Apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
  bool IsIdentity() const {
    return translation.isZero(0) &&
           rotation.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs(), 0);
  }
  Eigen::Isometry3d ToIsometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = rotation.normalized().toRotationMatrix();
    t.translation() = translation;
    return t;
  }
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_GEOMETRY_POSE_H_
