#include "services/scanplan/coverage_model.h"

#include <algorithm>
#include <cmath>

namespace scanforge {

CoverageModel::CoverageModel(const ScanplanOptions& o)
    : cell_(o.cell),
      height_(o.scanner_height),
      resolution_(o.resolution_mrad * 1e-3),
      target_(o.TargetLines()),
      cos_max_incidence_(std::cos(o.max_incidence_deg * M_PI / 180)) {
  const double h2 = height_ * height_;
  const double tan_min = std::tan(o.min_incidence_deg * M_PI / 180);
  const double tan_max = std::tan(o.max_incidence_deg * M_PI / 180);
  // ρ > h tan θmin and √(ρ² + h²) > d-; ρ < h tan θmax and √(ρ² + h²) < d+ (strict, as (6.9)
  // and (6.10)).
  const double lo2 = std::max(h2 * tan_min * tan_min, o.min_range * o.min_range - h2);
  const double hi2 = std::min(h2 * tan_max * tan_max, o.max_range * o.max_range - h2);
  lo2_ = lo2 / (cell_ * cell_);
  hi2_ = std::max(hi2, 0.0) / (cell_ * cell_);
  max_distance_m_ = std::sqrt(std::max(hi2, 0.0));
  reach_ = static_cast<int>(std::ceil(std::sqrt(hi2_))) + 1;
  stride_ = 2 * reach_ + 1;
  table_.assign(static_cast<size_t>(stride_) * stride_, 0.0f);
  for (int dy = -reach_; dy <= reach_; ++dy) {
    for (int dx = -reach_; dx <= reach_; ++dx) {
      if (!InRange(dy, dx)) continue;
      const double rho =
          cell_ * std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy);
      table_[(dy + reach_) * stride_ + dx + reach_] = static_cast<float>(std::min(F(rho), target_));
    }
  }
}

double CoverageModel::F(double rho) const {
  return (std::atan((2 * rho + cell_) / (2 * height_)) -
          std::atan((2 * rho - cell_) / (2 * height_))) /
         resolution_;
}

}  // namespace scanforge
