#ifndef SCANFORGE_SERVICES_SCANPLAN_SEQUENCE_REPLAY_H_
#define SCANFORGE_SERVICES_SCANPLAN_SEQUENCE_REPLAY_H_

#include <cstdint>
#include <vector>

#include "services/scanplan/coverage_state.h"
#include "services/scanplan/visibility.h"

namespace scanforge {

// A sequence of stations replayed from an empty grid: each one's gain (6.12, 6.13) and its
// overlap (6.3) with the ones before it.
struct SequenceReplay {
  std::vector<double> gains;
  std::vector<double> overlaps;  // 1 for the first
  int first_violation = -1;      // position of the first station after the first below τ
  bool feasible() const { return first_violation < 0; }
};

// Replays `stations` (indices into `set`) in order into `state` (which should start empty). With
// stop_at_violation the replay ends at the first station below τ.
SequenceReplay ReplaySequence(const VisibilitySet& set, const std::vector<int32_t>& stations,
                              double tau, bool stop_at_violation, CoverageState& state);

// Whether every station after the first overlaps the ones before it by at least τ.
bool SatisfiesOverlap(const PlanGrid& grid, const CoverageModel& model, const VisibilitySet& set,
                      const std::vector<int32_t>& stations, double tau);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_SEQUENCE_REPLAY_H_
