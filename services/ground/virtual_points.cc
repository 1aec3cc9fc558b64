#include "services/ground/virtual_points.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "absl/strings/str_cat.h"

namespace scanforge {

absl::StatusOr<VirtualPoint> ExtractVirtualPoint(const v1::ScanRecord& scan,
                                                 const VirtualPointOptions& options) {
  const std::string who = absl::StrCat("scan ", scan.index(), " '", scan.name(), "'");
  if (!scan.has_origin()) {
    return absl::NotFoundError(absl::StrCat(who, ": no scanner position"));
  }
  const v1::HeightHistogram& histogram = scan.near_heights();
  double phi1 = options.phi1_deg;
  if (options.auto_band) {
    int lowest = 0;
    bool any = false;
    for (const auto& band : histogram.bands()) {
      if (band.bins_size() == 0) continue;
      lowest = any ? std::min(lowest, band.elevation_deg()) : band.elevation_deg();
      any = true;
    }
    if (!any) return absl::NotFoundError(absl::StrCat(who, ": no returns below the station"));
    phi1 = lowest;
  }
  const double phi2 = phi1 + options.band_width_deg;

  // Sum the band's elevation degrees into one height histogram.
  std::map<int32_t, uint64_t> bins;
  for (const auto& band : histogram.bands()) {
    if (band.elevation_deg() < phi1 || band.elevation_deg() >= phi2) continue;
    for (int i = 0; i < band.bins_size() && i < band.counts_size(); ++i) {
      bins[band.bins(i)] += band.counts(i);
    }
  }
  VirtualPoint point;
  point.scan = scan.index();
  point.scan_name = scan.name();
  for (const auto& [bin, count] : bins) point.band_count += count;
  if (bins.empty()) {
    return absl::NotFoundError(
        absl::StrCat(who, ": no returns in the band [", phi1, "°, ", phi2, "°)"));
  }
  auto count_at = [&bins](int32_t bin) -> uint64_t {
    auto it = bins.find(bin);
    return it == bins.end() ? 0 : it->second;
  };
  auto peak = std::max_element(bins.begin(), bins.end(),
                               [](const auto& a, const auto& b) { return a.second < b.second; });
  const double threshold = options.beta * static_cast<double>(peak->second);
  // Grow [low, high] while one of the next neighbour_bins bins beyond an edge is above threshold.
  int32_t low = peak->first, high = peak->first;
  for (bool grew = true; grew;) {
    grew = false;
    for (int step = 1; step <= options.neighbour_bins; ++step) {
      if (count_at(high + step) > threshold) {
        high += step;
        grew = true;
        break;
      }
    }
    for (int step = 1; step <= options.neighbour_bins; ++step) {
      if (count_at(low - step) > threshold) {
        low -= step;
        grew = true;
        break;
      }
    }
  }
  uint64_t in_peak = 0;
  double weighted = 0;
  const double size = histogram.bin_size();
  for (int32_t bin = low; bin <= high; ++bin) {
    const uint64_t b = count_at(bin);
    in_peak += b;
    weighted += static_cast<double>(b) * (bin + 0.5) * size;  // h_i: the bin's centre
  }
  // A peak holding less than a tenth of the band is no floor: clutter or a mixed scene.
  if (in_peak * 10 < point.band_count) {
    return absl::FailedPreconditionError(
        absl::StrCat(who, ": its height histogram has no clear peak (", in_peak, " of ",
                     point.band_count, " returns in the highest)"));
  }
  point.point = Eigen::Vector3d(scan.origin().x(), scan.origin().y(), weighted / in_peak);
  point.station_z = scan.origin().z();
  point.band_low_deg = phi1;
  point.peak_count = peak->second;
  point.peak_width = high - low + 1;
  point.peak_span = point.peak_width * size;
  const double height = point.station_z - point.point.z();
  constexpr double kDegToRad = 3.14159265358979323846 / 180;
  if (phi2 < 0 && height > 0) point.ring_radius = height / std::tan(-phi2 * kDegToRad);
  return point;
}

void ScoreVirtualPoints(std::vector<VirtualPoint>& points) {
  if (points.empty()) return;
  uint64_t best_peak = 0;
  int narrowest = points[0].peak_width;
  for (const VirtualPoint& p : points) {
    best_peak = std::max(best_peak, p.peak_count);
    narrowest = std::min(narrowest, p.peak_width);
  }
  for (VirtualPoint& p : points) {
    p.accuracy = 0.5 * static_cast<double>(p.peak_count) / static_cast<double>(best_peak) +
                 0.5 * static_cast<double>(narrowest) / static_cast<double>(p.peak_width);
  }
}

}  // namespace scanforge
