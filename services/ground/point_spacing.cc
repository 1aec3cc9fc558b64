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

}  // namespace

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
  std::vector<double> heights;
  for (const v1::ScanRecord& scan : scans) {
    ScanSpacing s;
    s.scan = scan.index();
    s.scan_name = scan.name();
    s.step_rad = ScanAngularStep(scan);
    s.step_from_grid = scan.columns() > 1;
    absl::StatusOr<VirtualPoint> floor = ExtractVirtualPoint(scan, virtual_points);
    if (floor.ok() && floor->station_z > floor->point.z()) {
      s.scanner_height = floor->station_z - floor->point.z();
      heights.push_back(s.scanner_height);
    }
    out.scans.push_back(s);
  }
  double fallback_height = rule.default_height_m;
  if (!heights.empty()) {
    std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
    fallback_height = heights[heights.size() / 2];
  }
  double widest = 0;
  for (size_t i = 0; i < scans.size(); ++i) {
    ScanSpacing& s = out.scans[i];
    if (s.scanner_height <= 0) s.scanner_height = fallback_height;
    double nearest = std::numeric_limits<double>::infinity();
    if (scans[i].has_origin()) {
      for (size_t j = 0; j < scans.size(); ++j) {
        if (j == i || !scans[j].has_origin()) continue;
        const double d = std::hypot(scans[i].origin().x() - scans[j].origin().x(),
                                    scans[i].origin().y() - scans[j].origin().y());
        // Two scans from one station (a second resolution, a colour pass) share its cell.
        if (d > 0.5) nearest = std::min(nearest, d);
      }
    }
    s.reach = std::isfinite(nearest) ? 0.75 * nearest : rule.lone_reach_m;
    const double h = s.scanner_height;
    s.ring_spacing = (s.reach * s.reach + h * h) * s.step_rad / h;
    widest = std::max(widest, s.ring_spacing);
  }
  const double radius = std::clamp(rule.ring_factor * widest, rule.min_radius, rule.max_radius);
  out.grow_radius = radius;
  out.normal_radius = std::min(radius, rule.max_normal_radius);
  out.voxel_size =
      std::clamp(RoundTo(radius / rule.radius_per_voxel, 0.0005), rule.min_voxel, rule.max_voxel);
  out.grid_resolution =
      std::clamp(RoundTo(radius / rule.radius_per_cell, 0.005), rule.min_cell, rule.max_cell);
  return out;
}

}  // namespace scanforge
