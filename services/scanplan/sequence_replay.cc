#include "services/scanplan/sequence_replay.h"

namespace scanforge {

SequenceReplay ReplaySequence(const VisibilitySet& set, const std::vector<int32_t>& stations,
                              double tau, bool stop_at_violation, CoverageState& state) {
  SequenceReplay replay;
  for (size_t k = 0; k < stations.size(); ++k) {
    const int32_t id = stations[k];
    double overlap = 1;
    if (k > 0) {
      const double total = set.Total(id);
      overlap = total > 0 ? state.Evaluate(set.cell(id), set.Runs(id)).overlap_lines / total : 0;
      if (overlap < tau && replay.first_violation < 0) {
        replay.first_violation = static_cast<int>(k);
        if (stop_at_violation) return replay;
      }
    }
    replay.overlaps.push_back(overlap);
    replay.gains.push_back(state.Add(set.cell(id), set.Runs(id)));
  }
  return replay;
}

bool SatisfiesOverlap(const PlanGrid& grid, const CoverageModel& model, const VisibilitySet& set,
                      const std::vector<int32_t>& stations, double tau) {
  CoverageState state(grid, model);
  return ReplaySequence(set, stations, tau, true, state).feasible();
}

}  // namespace scanforge
