#include "services/ground/cone_volume.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scanforge {

ConeVolume::ConeVolume(const std::vector<VirtualPoint>& inliers, Slopes slopes) : slopes_(slopes) {
  cones_.reserve(inliers.size());
  for (const VirtualPoint& g : inliers) {
    cones_.push_back({g.point.x(), g.point.y(), g.point.z(), 0.5 * g.peak_span, g.ring_radius});
  }
}

ConeVolume::Region ConeVolume::RegionFor(double min_x, double min_y, double max_x,
                                         double max_y) const {
  struct Range {
    double near, far;  // horizontal distance from the apex to the rectangle's nearest/farthest
  };
  std::vector<Range> ranges(cones_.size());
  double lowest_upper = std::numeric_limits<double>::infinity();
  double highest_lower = -lowest_upper;
  for (size_t i = 0; i < cones_.size(); ++i) {
    const Region::Cone& c = cones_[i];
    const double dx = std::max({min_x - c.x, 0.0, c.x - max_x});
    const double dy = std::max({min_y - c.y, 0.0, c.y - max_y});
    const double fx = std::max(std::abs(c.x - min_x), std::abs(c.x - max_x));
    const double fy = std::max(std::abs(c.y - min_y), std::abs(c.y - max_y));
    ranges[i] = {std::hypot(dx, dy), std::hypot(fx, fy)};
    // Over the rectangle, cone i's upper bound is at most z + η/2 + rise(far), its lower at
    // least z - η/2 - rise(far); a cone whose best case is looser than another's worst never
    // decides.
    lowest_upper = std::min(lowest_upper, c.z + c.Reach(slopes_, ranges[i].far));
    highest_lower = std::max(highest_lower, c.z - c.Reach(slopes_, ranges[i].far));
  }
  Region region;
  region.slopes_ = slopes_;
  for (size_t i = 0; i < cones_.size(); ++i) {
    const Region::Cone& c = cones_[i];
    const double reach = c.Reach(slopes_, ranges[i].near);
    if (c.z + reach <= lowest_upper || c.z - reach >= highest_lower) region.cones_.push_back(c);
  }
  return region;
}

bool ConeVolume::Region::Contains(double x, double y, double z) const {
  if (cones_.empty()) return false;
  for (const Cone& c : cones_) {
    const double dx = x - c.x, dy = y - c.y;
    const double reach = c.Reach(slopes_, std::sqrt(dx * dx + dy * dy));
    if (std::abs(z - c.z) > reach) return false;
  }
  return true;
}

}  // namespace scanforge
