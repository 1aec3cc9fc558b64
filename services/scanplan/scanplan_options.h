#ifndef SCANFORGE_SERVICES_SCANPLAN_SCANPLAN_OPTIONS_H_
#define SCANFORGE_SERVICES_SCANPLAN_SCANPLAN_OPTIONS_H_

#include <string>

#include "absl/status/status.h"

namespace scanforge {

// Every parameter of the scan planning (thesis §6.2-6.4), defaulted as in the thesis's
// experiments (§6.4: h = 2 m, r = 1.25 mrad, d- = 0.4 m, d+ = 120 m, θmax = 87.5°, θmin = 0°,
// τ = 33 %; δ = 0.5 m and R = 50 as in Figs. 6.6 and 6.11).
struct ScanplanOptions {
  double cell = 0.5;                // δ, m
  double lines_per_m2 = 50;         // R: the constraint (6.2) asks R δ² lines of every cell
  double overlap = 0.33;            // τ of (6.3)
  double scanner_height = 2;        // h, m
  double resolution_mrad = 1.25;    // r
  double min_range = 0.4;           // d-, m
  double max_range = 120;           // d+, m
  double max_incidence_deg = 87.5;  // θmax of (6.8) and (6.9)
  double min_incidence_deg = 0;     // θmin of (6.9)
  // The DXF layer of the elements taller than the scanner; a DXF without it is read whole, and
  // "*" reads every layer.
  std::string layer = "H2000";

  // Beyond the thesis: the removal pass and the swaps after the greedy, and the walking order.
  bool reduce = true;
  bool route = true;
  // The swaps replace two stations at most this far apart (m) by one candidate within
  // swap_margin_m of the pair's midpoint plus half their distance.
  double swap_pair_distance_m = 12;
  double swap_margin_m = 2;
  // Rounds of (removal pass, swaps) while they still remove stations.
  int reduction_rounds = 4;
  // Improvement passes (2-opt and relocations) over the walking route.
  int route_passes = 30;

  int threads = 2;

  // R δ²: the lines a cell needs, the cap of (6.4).
  double TargetLines() const { return lines_per_m2 * cell * cell; }
  // InvalidArgument naming the parameter out of range (θmin ≥ θmax, d- ≥ d+, ...).
  absl::Status Validate() const;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_SCANPLAN_OPTIONS_H_
