// The inner loops of the planner: every candidate evaluation is a pass over its runs, two
// min-and-add reductions over contiguous floats that -O3 vectorises (this file may reorder the
// float sums, see CMakeLists.txt; the order is still fixed, so results repeat).
#include "services/scanplan/coverage_state.h"

#include <algorithm>

namespace scanforge {
namespace {

// A cell's remaining need below this share of R δ² counts as met: sums of float lines that
// should meet R δ² exactly may fall short by a rounding.
constexpr float kFullShare = 1e-6f;

}  // namespace

CoverageState::CoverageState(const PlanGrid& grid, const CoverageModel& model)
    : grid_(grid),
      model_(model),
      target_(static_cast<float>(model.target())),
      remaining_(static_cast<size_t>(grid.frame.cells()), target_) {}

CoverageState::Evaluation CoverageState::Evaluate(int64_t cell,
                                                  absl::Span<const VisibilityRun> runs) const {
  const int reach = model_.reach();
  const int64_t width = grid_.frame.width;
  const float target = target_;
  Evaluation e;
  for (const VisibilityRun& run : runs) {
    const float* c = model_.Row(run.dy) + run.x0 + reach;
    const float* rem = remaining_.data() + cell + run.dy * width + run.x0;
    float gain = 0, overlap = 0;
    for (int i = 0; i < run.length; ++i) {
      gain += std::min(c[i], rem[i]);
      overlap += std::min(c[i], target - rem[i]);
    }
    e.gain += gain;
    e.overlap_lines += overlap;
  }
  return e;
}

double CoverageState::Add(int64_t cell, absl::Span<const VisibilityRun> runs, TileGains* tiles) {
  const int reach = model_.reach();
  const int64_t width = grid_.frame.width;
  const float floor = target_ * kFullShare;
  double total = 0;
  for (const VisibilityRun& run : runs) {
    const float* c = model_.Row(run.dy) + run.x0 + reach;
    const int64_t first = cell + run.dy * width + run.x0;
    float* rem = remaining_.data() + first;
    float gain = 0;
    for (int i = 0; i < run.length; ++i) {
      const float take = std::min(c[i], rem[i]);
      const float left = rem[i] - take;
      gain += rem[i] - (left < floor ? 0.0f : left);
      rem[i] = left < floor ? 0.0f : left;
    }
    total += gain;
    if (tiles != nullptr && gain > 0) {
      const int row = grid_.Row(first);
      const int col0 = grid_.Col(first);
      for (int col = col0 >> tiles->shift; col <= (col0 + run.length - 1) >> tiles->shift; ++col) {
        const int32_t t = (row >> tiles->shift) * tiles->width + col;
        if (tiles->gain[t] == 0) tiles->touched.push_back(t);
        // The run's whole gain on each tile it spans: an upper bound, as the wake-up needs.
        tiles->gain[t] += gain;
      }
    }
  }
  return total;
}

TileGains CoverageState::NewTileGains() const {
  TileGains tiles;
  tiles.width = (grid_.frame.width + (1 << tiles.shift) - 1) >> tiles.shift;
  const int height = (grid_.frame.height + (1 << tiles.shift) - 1) >> tiles.shift;
  tiles.gain.assign(static_cast<size_t>(tiles.width) * height, 0.0);
  return tiles;
}

}  // namespace scanforge
