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

void CorridorFilter::Select(const PointBlock& block, std::vector<Eigen::Vector3d>& selected) const {
  for (size_t i = 0; i < block.size(); ++i) {
    const Eigen::Vector3d p(block.x[i], block.y[i], block.z[i]);
    if (p.x() < bounds_.min.x() || p.x() > bounds_.max.x() || p.y() < bounds_.min.y() ||
        p.y() > bounds_.max.y() || p.z() > bounds_.max_z) {
      continue;
    }
    if (EnvironmentFilter(p, passes_above_, floor_margin_)) {
      selected.push_back(p);
      continue;
    }
    if (!EnvironmentFilter(p, fails_below_, floor_margin_)) continue;
    const double floor_height = floor_.HeightAt(p.x(), p.y()).value_or(bounds_.fallback_floor);
    if (EnvironmentFilter(p, floor_height, floor_margin_)) selected.push_back(p);
  }
}

}  // namespace scanforge
