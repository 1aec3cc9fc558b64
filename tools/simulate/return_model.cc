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

std::optional<Measurement> ReturnModel::MeasureMixed(double distance, double cos_incidence,
                                                     Label label, double second_distance,
                                                     double second_cos_incidence,
                                                     Label second_label, double weight,
                                                     Random& noise) const {
  if (distance < options_.min_range || cos_incidence < min_cos_incidence_) return std::nullopt;
  const double blended = distance + weight * (second_distance - distance);
  const double sigma = options_.range_noise + options_.range_noise_per_m * blended;
  const double range = blended + sigma * noise.Normal();
  const double intensity = (1 - weight) * Reflected(distance, cos_incidence, label) +
                           weight * Reflected(second_distance, second_cos_incidence, second_label) +
                           options_.intensity_noise * noise.Normal();
  return Measurement{range, static_cast<float>(std::clamp(intensity, 0.0, 1.0))};
}

Measurement ReturnModel::MeasureOutlier(Random& noise) const {
  const double range = noise.Uniform(options_.min_range, options_.max_range);
  const double ceiling = options_.reflectivity[static_cast<size_t>(Label::kOutlier)];
  return Measurement{range, static_cast<float>(noise.Uniform(0, ceiling))};
}

double ReturnModel::Reflected(double distance, double cos_incidence, Label label) const {
  return options_.reflectivity[static_cast<size_t>(label)] * cos_incidence *
         std::exp(-distance / options_.intensity_falloff_m);
}

}  // namespace scanforge::simulate
