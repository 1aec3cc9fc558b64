#include "services/floorplan/range_images.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "services/floorplan/fast_atan2.h"

namespace scanforge {

RangeImages::RangeImages(std::vector<Eigen::Vector3d> origins, std::vector<double> steps,
                         double bin_rad)
    : origins_(std::move(origins)),
      steps_(std::move(steps)),
      bin_(bin_rad),
      azimuths_(static_cast<int>(std::ceil(2 * std::numbers::pi / bin_rad))),
      elevations_(static_cast<int>(std::ceil(std::numbers::pi / bin_rad)) + 1),
      ranges_(origins_.size() * static_cast<size_t>(azimuths_) * elevations_, kNone) {}

namespace {

// The bin of `angle` + `offset` (>= 0) by FastAtan2's `fast` angle; by libm's, exact(), within
// rounding of a bin's edge, so every point falls in the bin it always fell in.
template <typename Exact>
int AngleBin(double fast, double offset, double bin, Exact exact) {
  constexpr double kEdge = 1e-9;  // of a bin: FastAtan2 and the planar distance err far less
  const double q = (fast + offset) / bin;
  const double f = q - std::floor(q);
  if (f > kEdge && f < 1 - kEdge) return static_cast<int>(q);
  return static_cast<int>((exact() + offset) / bin);
}

}  // namespace

void RangeImages::Direction(uint32_t scan, const Eigen::Vector3d& point, int* az, int* el,
                            double* range) const {
  const Eigen::Vector3d d = point - origins_[scan];
  *range = d.norm();
  const double planar = std::sqrt(d.x() * d.x() + d.y() * d.y());
  const int azimuth = AngleBin(FastAtan2(d.y(), d.x()), std::numbers::pi, bin_,
                               [&] { return std::atan2(d.y(), d.x()); });
  const int elevation = AngleBin(FastAtan2(d.z(), planar), std::numbers::pi / 2, bin_,
                                 [&] { return std::atan2(d.z(), std::hypot(d.x(), d.y())); });
  *az = std::clamp(azimuth, 0, azimuths_ - 1);
  *el = std::clamp(elevation, 0, elevations_ - 1);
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
