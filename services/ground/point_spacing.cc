#include "services/ground/point_spacing.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scanforge {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The field of view a scan's points are spread over when it has no grid: 360° of azimuth,
// elevations from -60° to +90° (a tripod's blind cone below).
constexpr double kFieldOfViewRad2 = 2 * kPi * (150.0 * kPi / 180.0);

double RoundTo(double value, double step) { return std::round(value / step) * step; }

// The median of `values` (the upper one of an even count); `empty` where there are none.
double Median(std::vector<double> values, double empty) {
  if (values.empty()) return empty;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace

double ScannerHeight(const VirtualPoint& floor) {
  return floor.station_z > floor.point.z() ? floor.station_z - floor.point.z() : 0;
}

std::vector<double> ScannerHeights(std::vector<double> measured, const SpacingRule& rule) {
  std::vector<double> known;
  for (double h : measured) {
    if (h > 0) known.push_back(h);
  }
  const double median = Median(std::move(known), rule.default_height_m);
  for (double& h : measured) {
    if (!(h > 0)) h = median;
  }
  return measured;
}

double RingSpacing(double rho, double h, double step_rad) {
  return (rho * rho + h * h) * step_rad / h;
}

std::vector<double> StationReach(const std::vector<v1::ScanRecord>& scans,
                                 const v1::BoundingBox& bounds, const SpacingRule& rule) {
  // Samples on a grid of at most this many a side; scans whose origins lie within kCoStation of
  // each other share a cell (a second resolution or a colour pass from one station).
  constexpr int kReachSamples = 200;
  constexpr double kCoStation = 0.5;
  std::vector<double> reach(scans.size(), 0);
  std::vector<size_t> stations;
  for (size_t i = 0; i < scans.size(); ++i) {
    if (scans[i].has_origin()) stations.push_back(i);
  }
  const double min_x = bounds.min().x(), min_y = bounds.min().y();
  const double extent = std::max(bounds.max().x() - min_x, bounds.max().y() - min_y);
  if (stations.empty() || !(extent > 0)) {
    std::fill(reach.begin(), reach.end(), rule.lone_reach_m);
    return reach;
  }
  // Each scan's station: the first scan whose origin lies within kCoStation of it.
  std::vector<size_t> station_of(stations.size());
  for (size_t k = 0; k < stations.size(); ++k) {
    const v1::Vector3& o = scans[stations[k]].origin();
    station_of[k] = k;
    for (size_t m = 0; m < k; ++m) {
      const v1::Vector3& p = scans[stations[m]].origin();
      if (std::hypot(o.x() - p.x(), o.y() - p.y()) <= kCoStation) {
        station_of[k] = station_of[m];
        break;
      }
    }
  }
  const double step = std::max(extent / kReachSamples, 0.05);
  std::vector<double> distance(stations.size());
  for (double y = min_y + step / 2; y < bounds.max().y(); y += step) {
    for (double x = min_x + step / 2; x < bounds.max().x(); x += step) {
      size_t nearest = 0;
      for (size_t k = 0; k < stations.size(); ++k) {
        const v1::Vector3& o = scans[stations[k]].origin();
        distance[k] = std::hypot(x - o.x(), y - o.y());
        if (distance[k] < distance[nearest]) nearest = k;
      }
      for (size_t k = 0; k < stations.size(); ++k) {
        const v1::ScanRecord& scan = scans[stations[k]];
        if (station_of[k] != station_of[nearest] || distance[k] <= reach[stations[k]]) continue;
        // Only where the scan measured anything: a station in a side room does not reach the
        // whole hall's box.
        if (scan.has_bounds() && (x < scan.bounds().min().x() || x > scan.bounds().max().x() ||
                                  y < scan.bounds().min().y() || y > scan.bounds().max().y())) {
          continue;
        }
        reach[stations[k]] = distance[k];
      }
    }
  }
  for (size_t i = 0; i < scans.size(); ++i) {
    if (!scans[i].has_origin()) reach[i] = rule.lone_reach_m;
  }
  return reach;
}

double ScanAngularStep(const v1::ScanRecord& scan) {
  if (scan.columns() > 1) return 2 * kPi / static_cast<double>(scan.columns());
  if (scan.point_count() == 0) return 0;
  return std::sqrt(kFieldOfViewRad2 / static_cast<double>(scan.point_count()));
}

absl::StatusOr<DerivedLengths> DeriveLengths(const SurveyReader& survey,
                                             const VirtualPointOptions& virtual_points,
                                             const SpacingRule& rule) {
  const v1::SurveyRecord& record = survey.record();
  std::vector<v1::ScanRecord> scans;
  scans.reserve(record.scan_count());
  for (uint32_t i = 0; i < record.scan_count(); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = survey.Scan(i);
    if (!scan.ok()) return scan.status();
    scans.push_back(*std::move(scan));
  }
  DerivedLengths out;
  std::vector<double> measured;
  for (const v1::ScanRecord& scan : scans) {
    ScanSpacing s;
    s.scan = scan.index();
    s.scan_name = scan.name();
    s.step_rad = ScanAngularStep(scan);
    s.step_from_grid = scan.columns() > 1;
    absl::StatusOr<VirtualPoint> floor = ExtractVirtualPoint(scan, virtual_points);
    measured.push_back(floor.ok() ? ScannerHeight(*floor) : 0);
    out.scans.push_back(s);
  }
  const std::vector<double> heights = ScannerHeights(std::move(measured), rule);
  const std::vector<double> reach = StationReach(scans, record.bounds(), rule);
  double widest = 0;
  std::vector<double> typical;  // each scan's ring spacing at half its cell's area
  for (size_t i = 0; i < scans.size(); ++i) {
    ScanSpacing& s = out.scans[i];
    s.scanner_height = heights[i];
    s.reach = reach[i];
    const double h = s.scanner_height;
    s.ring_spacing = RingSpacing(s.reach, h, s.step_rad);
    widest = std::max(widest, s.ring_spacing);
    typical.push_back(RingSpacing(s.reach / std::sqrt(2.0), h, s.step_rad));
  }
  const double radius = std::clamp(rule.ring_factor * widest, rule.min_radius, rule.max_radius);
  out.grow_radius = std::max(radius, rule.min_grow_radius);
  out.grow_ring_factor = rule.ring_factor;
  if (rule.ring_factor * widest > rule.max_radius) {
    out.sparse_grow_radius = std::min(rule.ring_factor * widest, rule.max_sparse_radius);
  }
  out.normal_radius = std::min(radius, rule.max_normal_radius);
  out.voxel_size =
      std::clamp(RoundTo(radius / rule.radius_per_voxel, 0.0005), rule.min_voxel, rule.max_voxel);
  const double median = Median(std::move(typical), 0);
  out.grid_resolution = std::clamp(RoundTo(rule.ring_factor * median / rule.radius_per_cell, 0.005),
                                   rule.min_cell, rule.max_cell);
  return out;
}

}  // namespace scanforge
