#ifndef SCANFORGE_SERVICES_SCANPLAN_COVERAGE_STATE_H_
#define SCANFORGE_SERVICES_SCANPLAN_COVERAGE_STATE_H_

#include <cstdint>
#include <vector>

#include "absl/types/span.h"
#include "services/scanplan/coverage_model.h"
#include "services/scanplan/plan_grid.h"
#include "services/scanplan/visibility.h"

namespace scanforge {

// Gains of the stations added to a CoverageState, summed per square tile of cells: what the
// greedy needs to know which blocked candidates' overlap may have grown.
struct TileGains {
  int shift = 4;  // tiles of 2^shift cells a side
  int width = 0;  // tiles a row
  std::vector<double> gain;
  std::vector<int32_t> touched;  // tiles with gain > 0 since the last Clear()

  void Clear() {
    for (int32_t t : touched) gain[t] = 0;
    touched.clear();
  }
};

// The cumulative coverage grid g of §6.3, held as what each cell still lacks, R δ² - g, so that a
// full cell is exactly 0 however its lines were summed.
class CoverageState {
 public:
  CoverageState(const PlanGrid& grid, const CoverageModel& model);

  // Σ I (6.12, 6.13) and the numerator of O (6.13) of a station in `cell` seen through `runs`.
  struct Evaluation {
    double gain = 0;
    double overlap_lines = 0;
  };
  Evaluation Evaluate(int64_t cell, absl::Span<const VisibilityRun> runs) const;
  // (6.15): g += I. Returns the gain; adds it per tile to `tiles` if given.
  double Add(int64_t cell, absl::Span<const VisibilityRun> runs, TileGains* tiles = nullptr);

  float target() const { return target_; }
  float remaining(int64_t cell) const { return remaining_[cell]; }
  // g of the cell, its cumulative lines capped at R δ².
  float lines(int64_t cell) const { return target_ - remaining_[cell]; }
  bool covered(int64_t cell) const { return remaining_[cell] == 0; }
  TileGains NewTileGains() const;

 private:
  const PlanGrid& grid_;
  const CoverageModel& model_;
  float target_;
  std::vector<float> remaining_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_COVERAGE_STATE_H_
