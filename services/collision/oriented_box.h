#ifndef SCANFORGE_SERVICES_COLLISION_ORIENTED_BOX_H_
#define SCANFORGE_SERVICES_COLLISION_ORIENTED_BOX_H_

#include <array>
#include <vector>

#include "Eigen/Core"
#include "services/collision/convex_hull.h"

namespace scanforge {

// An oriented bounding box: centre, orthonormal axes (the columns of `axes`) and half extents
// along them.
struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();

  bool Contains(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d local = axes.transpose() * (p - center);
    return (local.cwiseAbs() - half).maxCoeff() <= kBoundaryTolerance;
  }
  // The distance from p to the box (0 inside): a lower bound of the distance to anything in it.
  double Distance(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d local = axes.transpose() * (p - center);
    return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
  }
  double Volume() const { return 8 * half.prod(); }
  std::array<Eigen::Vector3d, 8> Corners() const;
};

// The box of least volume among those aligned with the points' principal axes and with the
// frame's own axes (parts are often boxes drawn along the vehicle's axes, where PCA of a few
// vertices can tilt).
OrientedBox FitOrientedBox(const std::vector<Eigen::Vector3d>& points);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_ORIENTED_BOX_H_
