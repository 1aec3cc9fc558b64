#include "services/floorplan/voxel_size.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "Eigen/Core"
#include "services/ground/point_spacing.h"

namespace scanforge {

absl::StatusOr<double> DeriveVoxelSize(const SurveyReader& survey, const VoxelSizeRule& rule) {
  std::vector<Eigen::Vector2d> stations;
  std::vector<double> steps;
  for (uint32_t i = 0; i < survey.record().scan_count(); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = survey.Scan(i);
    if (!scan.ok()) return scan.status();
    stations.emplace_back(scan->origin().x(), scan->origin().y());
    steps.push_back(ScanAngularStep(*scan));
  }
  double coarsest = 0;
  for (size_t i = 0; i < stations.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < stations.size(); ++j) {
      const double d = (stations[j] - stations[i]).norm();
      if (j != i && d > 0.5) nearest = std::min(nearest, d);  // two scans from one tripod: one
    }
    const double distance = std::isfinite(nearest) ? nearest : rule.lone_distance_m;
    coarsest = std::max(coarsest, steps[i] * distance);
  }
  const double rounded = std::ceil(coarsest / 0.005 - 1e-9) * 0.005;
  return std::clamp(rounded, rule.min_voxel, rule.max_voxel);
}

}  // namespace scanforge
