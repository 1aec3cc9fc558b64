#include "tools/simulate/scanner_options.h"

#include "absl/strings/str_cat.h"

namespace scanforge::simulate {

std::array<double, kLabelCount> ScannerOptions::DefaultReflectivity() {
  std::array<double, kLabelCount> r{};
  r[static_cast<int>(Label::kFloor)] = 0.35;  // grey concrete
  r[static_cast<int>(Label::kRamp)] = 0.3;
  r[static_cast<int>(Label::kWall)] = 0.6;  // painted panels
  r[static_cast<int>(Label::kColumn)] = 0.5;
  r[static_cast<int>(Label::kCeiling)] = 0.7;
  r[static_cast<int>(Label::kRack)] = 0.4;     // orange and blue steel
  r[static_cast<int>(Label::kPallet)] = 0.55;  // wood and cardboard
  r[static_cast<int>(Label::kMezzanine)] = 0.45;
  r[static_cast<int>(Label::kDock)] = 0.3;
  r[static_cast<int>(Label::kTruckBed)] = 0.5;
  r[static_cast<int>(Label::kClutter)] = 0.6;
  r[static_cast<int>(Label::kMovingObject)] = 0.25;  // clothes, dark paint
  // Artefacts: a mixed pixel blends its two surfaces' intensities; an outlier's intensity is
  // uniform below this, a weak spurious return.
  r[static_cast<int>(Label::kOutlier)] = 0.1;
  return r;
}

absl::Status ScannerOptions::Validate() const {
  if (!(step_mrad > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("scanner: step ", step_mrad, " mrad must be > 0"));
  }
  if (!(min_elevation_deg >= -90 && min_elevation_deg < max_elevation_deg &&
        max_elevation_deg <= 90)) {
    return absl::InvalidArgumentError(absl::StrCat("scanner: elevation range [", min_elevation_deg,
                                                   ", ", max_elevation_deg,
                                                   "] must lie in [-90, 90]"));
  }
  if (!(min_range >= 0 && max_range > min_range)) {
    return absl::InvalidArgumentError("scanner: need 0 <= min_range < max_range");
  }
  if (tripod_height <= 0 || range_noise < 0 || range_noise_per_m < 0 || intensity_noise < 0 ||
      intensity_falloff_m <= 0 || max_incidence_deg <= 0 || max_incidence_deg > 90) {
    return absl::InvalidArgumentError(
        "scanner: tripod height, falloff and max incidence (<= 90) must be > 0, noise >= 0");
  }
  if (!(mixed_pixel_fraction >= 0 && outlier_fraction >= 0 &&
        mixed_pixel_fraction + outlier_fraction <= 1)) {
    return absl::InvalidArgumentError(
        "scanner: mixed-pixel and outlier fractions must be >= 0 and add up to at most 1");
  }
  if (!(max_tilt_deg >= 0 && max_tilt_deg <= 5)) {
    return absl::InvalidArgumentError(
        absl::StrCat("scanner: tilt ", max_tilt_deg, " degrees must lie in [0, 5]"));
  }
  return absl::OkStatus();
}

}  // namespace scanforge::simulate
