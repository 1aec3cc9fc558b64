#ifndef SCANFORGE_SERVICES_SCANPLAN_GREEDY_PLANNER_H_
#define SCANFORGE_SERVICES_SCANPLAN_GREEDY_PLANNER_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "services/scanplan/coverage_state.h"
#include "services/scanplan/plan_monitor.h"
#include "services/scanplan/visibility.h"

namespace scanforge {

// How the greedy finds each iteration's argmax (6.14).
enum class GreedySearch {
  // The thesis's way: every candidate's gain and overlap (6.12, 6.13) at every iteration.
  kExhaustive,
  // The same picks with lazy evaluation: gains only shrink as coverage grows, so a gain computed
  // earlier bounds the gain now, and a candidate is re-evaluated only when its bound tops the
  // queue; a candidate below the overlap threshold waits until the stations added since could
  // have lifted its overlap to τ (their gains on the tiles it sees, summed, reach its deficit).
  kLazy,
};

struct GreedyResult {
  std::vector<int32_t> stations;  // indices into the VisibilitySet, in the sequence's order
  std::vector<double> gains;      // Σ I of each when it was added
  std::vector<double> overlaps;   // O (6.13) of each when it was added; 1 for the first
  int64_t evaluations = 0;        // candidate evaluations (one pass over its runs each)
};

// The greedy of §6.3: from an empty grid, repeatedly the candidate of largest gain among those
// whose overlap with the stations before it is at least τ (any for the first), until no
// candidate adds a line. Ties go to the lower index (candidates ordered by position), so both
// searches give the same sequence on any number of threads. `state` ends as the cumulative
// coverage of the sequence.
absl::StatusOr<GreedyResult> RunGreedy(const PlanGrid& grid, const CoverageModel& model,
                                       const VisibilitySet& candidates, double tau,
                                       GreedySearch search, int threads, CoverageState& state,
                                       const PlanMonitor& monitor = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_GREEDY_PLANNER_H_
