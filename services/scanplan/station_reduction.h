#ifndef SCANFORGE_SERVICES_SCANPLAN_STATION_REDUCTION_H_
#define SCANFORGE_SERVICES_SCANPLAN_STATION_REDUCTION_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "services/scanplan/plan_monitor.h"
#include "services/scanplan/scanplan_options.h"
#include "services/scanplan/visibility.h"

namespace scanforge {

struct ReductionResult {
  std::vector<int32_t> stations;  // indices into the candidates' VisibilitySet, in order
  int removed = 0;                // stations dropped by the removal passes
  int swaps = 0;                  // pairs replaced by one station
};

// Fewer stations than the greedy's, both constraints kept: no floor cell's coverage min(Σ c, R δ²)
// drops (6.2), and every station after the first still overlaps the ones before it by τ (6.3), in
// the sequence's order with the removed ones left out.
//  - Removal pass: the stations from the last added to the first, each dropped if that holds.
//  - Swaps: two stations at most swap_pair_distance_m apart, nearest pairs first, replaced by one
//    candidate near their midpoint (at the earlier one's place in the order) if that holds.
// Rounds of both repeat while they remove stations (at most options.reduction_rounds).
absl::StatusOr<ReductionResult> ReduceStations(const PlanGrid& grid, const CoverageModel& model,
                                               const VisibilitySet& candidates,
                                               const ScanplanOptions& options,
                                               std::vector<int32_t> stations,
                                               const PlanMonitor& monitor = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_STATION_REDUCTION_H_
