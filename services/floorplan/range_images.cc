#include "services/floorplan/range_images.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

namespace scanforge {

RangeImages::RangeImages(std::vector<Eigen::Vector3d> origins, std::vector<double> steps,
                         double bin_rad)
    : origins_(std::move(origins)),
      steps_(std::move(steps)),
      bin_(bin_rad),
      azimuths_(static_cast<int>(std::ceil(2 * std::numbers::pi / bin_rad))),
      elevations_(static_cast<int>(std::ceil(std::numbers::pi / bin_rad)) + 1),
      ranges_(origins_.size() * static_cast<size_t>(azimuths_) * elevations_, kNone) {}

void RangeImages::Direction(uint32_t scan, const Eigen::Vector3d& point, int* az, int* el,
                            double* range) const {
  const Eigen::Vector3d d = point - origins_[scan];
  *range = d.norm();
  const double azimuth = std::atan2(d.y(), d.x()) + std::numbers::pi;
  const double elevation = std::atan2(d.z(), std::hypot(d.x(), d.y())) + std::numbers::pi / 2;
  *az = std::clamp(static_cast<int>(azimuth / bin_), 0, azimuths_ - 1);
  *el = std::clamp(static_cast<int>(elevation / bin_), 0, elevations_ - 1);
}

void RangeImages::Add(uint32_t scan, const Eigen::Vector3d& point) {
  int az, el;
  double range;
  Direction(scan, point, &az, &el, &range);
  const uint16_t value =
      static_cast<uint16_t>(std::min<double>(std::floor(range / kUnit), kNone - 1));
  std::atomic_ref<uint16_t> bin(ranges_[Bin(scan, az, el)]);
  uint16_t seen = bin.load(std::memory_order_relaxed);
  while (value < seen && !bin.compare_exchange_weak(seen, value, std::memory_order_relaxed)) {
  }
}

bool RangeImages::SawThrough(uint32_t scan, const Eigen::Vector3d& point, double margin,
                             double max_spacing) const {
  int az, el;
  double range;
  Direction(scan, point, &az, &el, &range);
  if (steps_[scan] * range > max_spacing) return false;
  for (int de = -1; de <= 1; ++de) {
    const int e = el + de;
    if (e < 0 || e >= elevations_) continue;
    for (int da = -1; da <= 1; ++da) {
      const int a = (az + da + azimuths_) % azimuths_;
      const uint16_t seen =
          std::atomic_ref<const uint16_t>(ranges_[Bin(scan, a, e)]).load(std::memory_order_relaxed);
      if (seen == kNone || seen * kUnit < range + margin) return false;
    }
  }
  return true;
}

}  // namespace scanforge
