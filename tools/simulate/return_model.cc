#include "tools/simulate/return_model.h"

#include <algorithm>
#include <cmath>

namespace scanforge::simulate {

ReturnModel::ReturnModel(const ScannerOptions& options)
    : options_(options), min_cos_incidence_(std::cos(options.max_incidence_deg * M_PI / 180)) {}

std::optional<Measurement> ReturnModel::Measure(double distance, double cos_incidence, Label label,
                                                Random& noise) const {
  if (distance < options_.min_range || cos_incidence < min_cos_incidence_) return std::nullopt;
  const double sigma = options_.range_noise + options_.range_noise_per_m * distance;
  const double range = distance + sigma * noise.Normal();
  const double reflectivity = options_.reflectivity[static_cast<size_t>(label)];
  const double intensity =
      reflectivity * cos_incidence * std::exp(-distance / options_.intensity_falloff_m) +
      options_.intensity_noise * noise.Normal();
  return Measurement{range, static_cast<float>(std::clamp(intensity, 0.0, 1.0))};
}

}  // namespace scanforge::simulate
