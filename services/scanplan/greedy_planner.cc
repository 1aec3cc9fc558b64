#include "services/scanplan/greedy_planner.h"

#include <algorithm>
#include <queue>

#include "absl/strings/str_cat.h"
#include "common/util/parallel_for.h"

namespace scanforge {
namespace {

// A blocked candidate is looked at again once the bound on its overlap's growth comes within
// this share of its total of its deficit: float sums may differ by a rounding.
constexpr double kWakeSlack = 1e-4;
// Stale candidates evaluated together (in parallel) per thread.
constexpr size_t kBatchPerThread = 48;

struct Entry {
  double gain;
  int32_t id;
  int32_t stamp;  // the iteration its gain was computed in
};

// The heap's top is the largest gain, the lowest index among equal gains.
struct Below {
  bool operator()(const Entry& a, const Entry& b) const {
    return a.gain < b.gain || (a.gain == b.gain && a.id > b.id);
  }
};

bool Better(double gain, int32_t id, double best_gain, int32_t best_id) {
  return gain > best_gain || (gain == best_gain && id < best_id);
}

void Record(GreedyResult& result, int32_t id, double gain, double overlap) {
  result.stations.push_back(id);
  result.gains.push_back(gain);
  result.overlaps.push_back(overlap);
}

absl::Status EvaluateAll(const VisibilitySet& set, const CoverageState& state,
                         const std::vector<int32_t>& ids, int threads,
                         std::vector<CoverageState::Evaluation>& out) {
  out.resize(ids.size());
  constexpr size_t kBlock = 64;
  return ParallelFor((ids.size() + kBlock - 1) / kBlock, threads, [&](size_t b) {
    for (size_t k = b * kBlock; k < std::min(ids.size(), (b + 1) * kBlock); ++k) {
      out[k] = state.Evaluate(set.cell(ids[k]), set.Runs(ids[k]));
    }
    return absl::OkStatus();
  });
}

absl::StatusOr<GreedyResult> RunExhaustive(const VisibilitySet& set, double tau, int threads,
                                           CoverageState& state, const PlanMonitor& monitor) {
  GreedyResult result;
  std::vector<int32_t> alive;
  for (size_t i = 0; i < set.size(); ++i) {
    if (set.Total(i) > 0) alive.push_back(static_cast<int32_t>(i));
  }
  std::vector<CoverageState::Evaluation> evaluations;
  while (!alive.empty()) {
    if (absl::Status s = monitor.CheckStop(); !s.ok()) return s;
    if (absl::Status s = EvaluateAll(set, state, alive, threads, evaluations); !s.ok()) return s;
    result.evaluations += static_cast<int64_t>(alive.size());
    const bool first = result.stations.empty();
    int32_t best = -1;
    CoverageState::Evaluation best_evaluation;
    std::vector<int32_t> still;
    for (size_t k = 0; k < alive.size(); ++k) {
      const CoverageState::Evaluation& e = evaluations[k];
      if (!(e.gain > 0)) continue;  // gains never grow back
      still.push_back(alive[k]);
      if (!first && e.overlap_lines < tau * set.Total(alive[k])) continue;
      if (best < 0 || Better(e.gain, alive[k], best_evaluation.gain, best)) {
        best = alive[k];
        best_evaluation = e;
      }
    }
    alive = std::move(still);
    if (best < 0) break;
    const double overlap = first ? 1.0 : best_evaluation.overlap_lines / set.Total(best);
    Record(result, best, state.Add(set.cell(best), set.Runs(best)), overlap);
    monitor.Progress("greedy", 0, absl::StrCat(result.stations.size(), " stations"));
  }
  return result;
}

// The reach of a candidate in tiles: every cell it sees lies in this box.
struct TileBox {
  int col0, col1, row0, row1;
};

absl::StatusOr<GreedyResult> RunLazy(const PlanGrid& grid, const CoverageModel& model,
                                     const VisibilitySet& set, double tau, int threads,
                                     CoverageState& state, const PlanMonitor& monitor) {
  GreedyResult result;
  std::priority_queue<Entry, std::vector<Entry>, Below> queue;
  std::vector<int32_t> all;
  for (size_t i = 0; i < set.size(); ++i) {
    if (set.Total(i) > 0) all.push_back(static_cast<int32_t>(i));
  }
  std::vector<CoverageState::Evaluation> evaluations;
  if (absl::Status s = EvaluateAll(set, state, all, threads, evaluations); !s.ok()) return s;
  result.evaluations += static_cast<int64_t>(all.size());
  std::vector<double> overlap_lines(set.size(), 0);
  for (size_t k = 0; k < all.size(); ++k) {
    if (evaluations[k].gain > 0) queue.push({evaluations[k].gain, all[k], 0});
    overlap_lines[all[k]] = evaluations[k].overlap_lines;
  }

  TileGains tiles = state.NewTileGains();
  const auto box_of = [&](int32_t id) {
    const int64_t cell = set.cell(id);
    const int r = model.reach();
    return TileBox{std::max(0, grid.Col(cell) - r) >> tiles.shift,
                   std::min(grid.frame.width - 1, grid.Col(cell) + r) >> tiles.shift,
                   std::max(0, grid.Row(cell) - r) >> tiles.shift,
                   std::min(grid.frame.height - 1, grid.Row(cell) + r) >> tiles.shift};
  };
  // Candidates below τ at their last evaluation: the gain then (a bound now), how many lines
  // their overlap lacked, and a bound on what it has gained since.
  struct Blocked {
    int32_t id;
    double gain;
    double deficit;
    double growth;
  };
  std::vector<Blocked> blocked;
  std::vector<int32_t> batch;
  const size_t batch_size = kBatchPerThread * static_cast<size_t>(threads);
  for (int32_t t = 0;; ++t) {
    if (absl::Status s = monitor.CheckStop(); !s.ok()) return s;
    int32_t chosen = -1;
    while (chosen < 0) {
      batch.clear();
      while (!queue.empty() && queue.top().stamp != t && batch.size() < batch_size) {
        batch.push_back(queue.top().id);
        queue.pop();
      }
      if (!batch.empty()) {
        if (absl::Status s = EvaluateAll(set, state, batch, threads, evaluations); !s.ok()) {
          return s;
        }
        result.evaluations += static_cast<int64_t>(batch.size());
        for (size_t k = 0; k < batch.size(); ++k) {
          overlap_lines[batch[k]] = evaluations[k].overlap_lines;
          if (evaluations[k].gain > 0) queue.push({evaluations[k].gain, batch[k], t});
        }
        continue;
      }
      if (queue.empty()) break;
      // Fresh and on top: no other candidate can gain more now.
      const Entry top = queue.top();
      queue.pop();
      const double needed = tau * set.Total(top.id);
      if (t == 0 || overlap_lines[top.id] >= needed) {
        chosen = top.id;
      } else {
        blocked.push_back({top.id, top.gain, needed - overlap_lines[top.id], 0});
      }
    }
    if (chosen < 0) break;
    const double overlap = t == 0 ? 1.0 : overlap_lines[chosen] / set.Total(chosen);
    tiles.Clear();
    Record(result, chosen, state.Add(set.cell(chosen), set.Runs(chosen), &tiles), overlap);
    // Each blocked candidate's overlap grew by at most the new gain on the tiles it can see.
    size_t kept = 0;
    for (Blocked& b : blocked) {
      const TileBox box = box_of(b.id);
      for (int32_t tile : tiles.touched) {
        const int col = tile % tiles.width, row = tile / tiles.width;
        if (col >= box.col0 && col <= box.col1 && row >= box.row0 && row <= box.row1) {
          b.growth += tiles.gain[tile];
        }
      }
      if (b.growth >= b.deficit - kWakeSlack * set.Total(b.id)) {
        queue.push({b.gain, b.id, -1});
      } else {
        blocked[kept++] = b;
      }
    }
    blocked.resize(kept);
    monitor.Progress("greedy", 0, absl::StrCat(result.stations.size(), " stations"));
  }
  return result;
}

}  // namespace

absl::StatusOr<GreedyResult> RunGreedy(const PlanGrid& grid, const CoverageModel& model,
                                       const VisibilitySet& candidates, double tau,
                                       GreedySearch search, int threads, CoverageState& state,
                                       const PlanMonitor& monitor) {
  if (search == GreedySearch::kExhaustive) {
    return RunExhaustive(candidates, tau, threads, state, monitor);
  }
  return RunLazy(grid, model, candidates, tau, threads, state, monitor);
}

}  // namespace scanforge
