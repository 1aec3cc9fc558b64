#include "services/collision/corridor_filter.h"

#include <algorithm>
#include <cmath>

namespace scanforge {
namespace {

// Metres kept between a point and the heights' range before the range decides it: far above
// the rounding of the bilinear weights, far below any floor margin.
constexpr double kRangeGuard = 1e-6;

}  // namespace

CorridorFilter::CorridorFilter(const FloorSurface& floor, const CorridorBounds& bounds,
                               double floor_margin)
    : floor_(floor), bounds_(bounds), floor_margin_(floor_margin) {
  double low = bounds.fallback_floor, high = low;
  for (float z : floor.grid().values()) {
    if (!std::isfinite(z)) continue;
    low = std::min<double>(low, z);
    high = std::max<double>(high, z);
  }
  // EnvironmentFilter at the highest and lowest f_g there can be.
  passes_above_ = high + kRangeGuard;
  fails_below_ = low - kRangeGuard;
}

bool CorridorFilter::AboveFloor(const Eigen::Vector3d& p) const {
  const double floor_height = floor_.HeightAt(p.x(), p.y()).value_or(bounds_.fallback_floor);
  return EnvironmentFilter(p, floor_height, floor_margin_);
}

void CorridorFilter::Box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const {
  // A kept point passed EnvironmentFilter above the lowest f_g there can be.
  *lo = Eigen::Vector3d(bounds_.min.x(), bounds_.min.y(), fails_below_ + floor_margin_);
  *hi = Eigen::Vector3d(bounds_.max.x(), bounds_.max.y(),
                        std::max(bounds_.max_z, fails_below_ + floor_margin_));
}

}  // namespace scanforge
