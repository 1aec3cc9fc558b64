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
  // 0.1 mm per 10 m (10 ppm).
  double range_noise = 0.001;
  double range_noise_per_m = 1e-5;
  // Scanner artefacts, as fractions of the rays (together at most 1; 0: none). A mixed pixel is
  // a beam whose footprint straddles its own surface and another one a grid step beside it: the
  // range is blended between the two (labelled kMixedPixel), which puts the point in the air
  // between foreground and background. Of the rays drawn for it, only those at an edge (the
  // neighbour their footprint reaches into hits another surface) blend; across one continuous
  // surface a footprint returns that surface's range, a plain return. An outlier is a return at
  // a uniformly random range within [min_range, max_range] along the ray (kOutlier), hit or no
  // hit.
  double mixed_pixel_fraction = 0;
  double outlier_fraction = 0;
  // Rays hitting a surface more obliquely than this (from its normal) give no return.
  double max_incidence_deg = 88;
  // Intensity = reflectivity(label) * cos(incidence) * exp(-range / intensity_falloff_m) plus
  // gaussian noise of intensity_noise, clamped to [0, 1].
  double intensity_falloff_m = 150;
  double intensity_noise = 0.01;
  // Each scan's frame is turned about z by a random yaw in [-max_yaw_deg, max_yaw_deg], so
  // scans are not axis-aligned.
  double max_yaw_deg = 20;
  // Scanners level themselves to a few hundredths of a degree: each scan's frame is also tilted
  // by a random angle up to max_tilt_deg about a random horizontal axis. The pose written with the
  // scan stays level, so the tilt is an error the survey carries; survey.json has the truth.
  double max_tilt_deg = 0;
  // Diffuse reflectivity per label: concrete, painted steel, cardboard, ...
  std::array<double, kLabelCount> reflectivity = DefaultReflectivity();

  static std::array<double, kLabelCount> DefaultReflectivity();
  absl::Status Validate() const;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SCANNER_OPTIONS_H_
