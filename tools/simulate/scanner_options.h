#ifndef SCANFORGE_TOOLS_SIMULATE_SCANNER_OPTIONS_H_
#define SCANFORGE_TOOLS_SIMULATE_SCANNER_OPTIONS_H_

#include <array>

#include "absl/status/status.h"
#include "tools/simulate/labels.h"

namespace scanforge::simulate {

// A phase-shift terrestrial laser scanner on a tripod, after the laser model of thesis §6.2.1:
// height h, angular resolution r, maximum incidence angle, minimum and maximum range, field of
// view. The defaults are a typical survey setting.
struct ScannerOptions {
  double tripod_height = 1.5;  // scanner centre above the floor at the station, m
  // Angular step, horizontal and vertical (mrad). Surveys use 1.2 mrad (~11 M rays a scan);
  // tests use 10-20 mrad.
  double step_mrad = 1.2;
  // Vertical field of view. Below min_elevation is the blind cone under the tripod, where the
  // scan has no points at all; +90 degrees is straight up.
  double min_elevation_deg = -60;
  double max_elevation_deg = 90;
  double min_range = 0.6;  // m; nearer surfaces give no return
  double max_range = 120;  // m; rays that hit nothing nearer give no return
  // Gaussian range noise: sigma = range_noise + range_noise_per_m * range, i.e. 1 mm plus
  // 0.1 mm per 10 m.
  double range_noise = 0.001;
  double range_noise_per_m = 1e-5;
  // Rays hitting a surface more obliquely than this (from its normal) give no return.
  double max_incidence_deg = 88;
  // Intensity = reflectivity(label) * cos(incidence) * exp(-range / intensity_falloff_m) plus
  // gaussian noise of intensity_noise, clamped to [0, 1].
  double intensity_falloff_m = 150;
  double intensity_noise = 0.01;
  // Each scan's frame is turned about z by a random yaw in [-max_yaw_deg, max_yaw_deg], so
  // scans are not axis-aligned; scanners level themselves, so there is no tilt.
  double max_yaw_deg = 20;
  // Diffuse reflectivity per label: concrete, painted steel, cardboard, ...
  std::array<double, kLabelCount> reflectivity = DefaultReflectivity();

  static std::array<double, kLabelCount> DefaultReflectivity();
  absl::Status Validate() const;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SCANNER_OPTIONS_H_
