#include "services/ground/grow_step_map.h"

#include <algorithm>
#include <cmath>

#include "services/ground/point_spacing.h"

namespace scanforge {

GrowStepMap::GrowStepMap(const std::vector<Station>& stations, double min_x, double min_y,
                         double max_x, double max_y, const Options& options)
    : options_(options), min_x_(min_x), min_y_(min_y) {
  const double cell = options_.cell;
  columns_ = std::max(1, static_cast<int>(std::ceil((max_x - min_x) / cell)));
  rows_ = std::max(1, static_cast<int>(std::ceil((max_y - min_y) / cell)));
  steps_.assign(static_cast<size_t>(columns_) * rows_, static_cast<float>(options_.max_step));
  for (const Station& s : stations) {
    if (!(s.height > 0 && s.step_rad > 0)) continue;
    // Beyond this ρ the station's rings ask for max_step or more: it paints only the disc
    // inside, so a survey of thousands of stations costs a few thousand cells each.
    const double rho2_max =
        options_.max_step * s.height / (options_.ring_factor * s.step_rad) - s.height * s.height;
    if (rho2_max <= 0) continue;
    const double rho_max = std::sqrt(rho2_max) + cell;
    const int c0 = std::max(0, static_cast<int>(std::floor((s.x - rho_max - min_x) / cell)));
    const int c1 =
        std::min(columns_ - 1, static_cast<int>(std::floor((s.x + rho_max - min_x) / cell)));
    const int r0 = std::max(0, static_cast<int>(std::floor((s.y - rho_max - min_y) / cell)));
    const int r1 =
        std::min(rows_ - 1, static_cast<int>(std::floor((s.y + rho_max - min_y) / cell)));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const double rho =
            std::hypot(min_x + (c + 0.5) * cell - s.x, min_y + (r + 0.5) * cell - s.y);
        const double step =
            std::clamp(options_.ring_factor * RingSpacing(rho, s.height, s.step_rad),
                       options_.min_step, options_.max_step);
        float& out = steps_[static_cast<size_t>(r) * columns_ + c];
        out = std::min(out, static_cast<float>(step));
      }
    }
  }
}

float GrowStepMap::At(double x, double y) const {
  const int c = static_cast<int>(std::floor((x - min_x_) / options_.cell));
  const int r = static_cast<int>(std::floor((y - min_y_) / options_.cell));
  if (c < 0 || r < 0 || c >= columns_ || r >= rows_) return static_cast<float>(options_.max_step);
  return steps_[static_cast<size_t>(r) * columns_ + c];
}

}  // namespace scanforge
