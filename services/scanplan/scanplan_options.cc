#include "services/scanplan/scanplan_options.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace scanforge {

absl::Status ScanplanOptions::Validate() const {
  const auto error = [](auto... parts) {
    return absl::InvalidArgumentError(absl::StrCat(parts...));
  };
  if (!(cell >= 0.05 && cell <= 5)) return error("cell: ", cell, " is outside 0.05 to 5 m");
  if (!(lines_per_m2 > 0 && std::isfinite(lines_per_m2))) {
    return error("lines_per_m2: ", lines_per_m2, " must be > 0");
  }
  if (!(overlap > 0 && overlap < 1)) return error("overlap: ", overlap, " must be in (0, 1)");
  if (!(scanner_height > 0 && scanner_height <= 100)) {
    return error("scanner_height: ", scanner_height, " must be in (0, 100] m");
  }
  if (!(resolution_mrad > 0 && resolution_mrad <= 100)) {
    return error("resolution_mrad: ", resolution_mrad, " must be in (0, 100]");
  }
  if (!(min_range >= 0 && std::isfinite(min_range))) {
    return error("min_range: ", min_range, " must be >= 0");
  }
  if (!(max_range > min_range && std::isfinite(max_range))) {
    return error("min_range, max_range: d- = ", min_range, " must be below d+ = ", max_range);
  }
  if (!(max_incidence_deg > 0 && max_incidence_deg < 90)) {
    return error("max_incidence_deg: ", max_incidence_deg, " must be in (0, 90)");
  }
  if (!(min_incidence_deg >= 0 && min_incidence_deg < max_incidence_deg)) {
    return error("min_incidence_deg, max_incidence_deg: theta_min = ", min_incidence_deg,
                 " must be >= 0 and below theta_max = ", max_incidence_deg);
  }
  // The farthest visible cell, in cells, must fit the int16 offsets of the visibility runs.
  const double reach = scanner_height * std::tan(max_incidence_deg * M_PI / 180);
  if (std::min(reach, max_range) / cell > 16000) {
    return error("cell: ", cell, " m is too fine for a reach of ", std::min(reach, max_range),
                 " m (at most 16000 cells)");
  }
  if (!(swap_pair_distance_m >= 0 && swap_margin_m >= 0)) {
    return error("swap_pair_distance_m, swap_margin_m: must be >= 0");
  }
  if (reduction_rounds < 0 || route_passes < 0) {
    return error("reduction_rounds, route_passes: must be >= 0");
  }
  if (threads < 1 || threads > 256) return error("threads: ", threads, " is outside 1 to 256");
  if (layer.empty()) return error("layer: empty (give a layer name or '*')");
  return absl::OkStatus();
}

}  // namespace scanforge
