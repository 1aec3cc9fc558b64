#include "services/collision/oriented_box.h"

#include <limits>

#include "Eigen/Eigenvalues"

namespace scanforge {
namespace {

OrientedBox BoxAlong(const Eigen::Matrix3d& axes, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d local = axes.transpose() * p;
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  OrientedBox box;
  box.axes = axes;
  box.center = axes * ((lo + hi) / 2);
  box.half = (hi - lo) / 2;
  return box;
}

}  // namespace

std::array<Eigen::Vector3d, 8> OrientedBox::Corners() const {
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    corners[i] = center + axes * sign.cwiseProduct(half);
  }
  return corners;
}

OrientedBox FitOrientedBox(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) covariance += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Matrix3d principal = solver.eigenvectors();
  // A right-handed frame, so the box's axes are a rotation.
  principal.col(2) = principal.col(0).cross(principal.col(1)).normalized();
  const OrientedBox pca = BoxAlong(principal, points);
  const OrientedBox aligned = BoxAlong(Eigen::Matrix3d::Identity(), points);
  return pca.Volume() < aligned.Volume() ? pca : aligned;
}

}  // namespace scanforge
