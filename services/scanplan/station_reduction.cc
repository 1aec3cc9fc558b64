#include "services/scanplan/station_reduction.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "absl/strings/str_cat.h"
#include "services/scanplan/sequence_replay.h"

namespace scanforge {
namespace {

// A cell may lose this share of R δ² to float rounding when stations are dropped.
constexpr double kLossShare = 1e-5;
// Overlap replays tried per pair before the swaps move on to the next pair.
constexpr int kReplaysPerPair = 8;

class Reducer {
 public:
  Reducer(const PlanGrid& grid, const CoverageModel& model, const VisibilitySet& set,
          const ScanplanOptions& options, std::vector<int32_t> stations)
      : grid_(grid),
        model_(model),
        set_(set),
        options_(options),
        stations_(std::move(stations)),
        sums_(static_cast<size_t>(grid.frame.cells()), 0),
        scratch_(sums_.size(), 0),
        candidate_of_cell_(sums_.size(), -1),
        is_station_(set.size(), false) {
    for (size_t i = 0; i < set.size(); ++i)
      candidate_of_cell_[set.cell(i)] = static_cast<int32_t>(i);
    for (int32_t id : stations_) {
      AddSums(id, 1);
      is_station_[id] = true;
    }
  }

  // Removal pass: the stations from the last added to the first.
  absl::StatusOr<int> RemovalPass(const PlanMonitor& monitor) {
    int removed = 0;
    for (size_t k = stations_.size(); k-- > 0;) {
      if (absl::Status s = monitor.CheckStop(); !s.ok()) return s;
      const int32_t id = stations_[k];
      CriticalCells({id});
      if (!critical_.empty()) continue;
      std::vector<int32_t> without = stations_;
      without.erase(without.begin() + static_cast<std::ptrdiff_t>(k));
      if (!SatisfiesOverlap(grid_, model_, set_, without, options_.overlap)) continue;
      AddSums(id, -1);
      is_station_[id] = false;
      stations_ = std::move(without);
      ++removed;
      monitor.Progress("reduce", 0, absl::StrCat(stations_.size(), " stations"));
    }
    return removed;
  }

  // Swaps until none is found; returns how many were made.
  absl::StatusOr<int> SwapPass(const PlanMonitor& monitor) {
    int swaps = 0;
    for (;;) {
      if (absl::Status s = monitor.CheckStop(); !s.ok()) return s;
      bool swapped = false;
      for (const auto& [distance, i, j] : Pairs()) {
        if (TrySwap(i, j)) {
          swapped = true;
          ++swaps;
          monitor.Progress("reduce", 0, absl::StrCat(stations_.size(), " stations"));
          break;
        }
      }
      if (!swapped) return swaps;
    }
  }

  const std::vector<int32_t>& stations() const { return stations_; }

 private:
  Eigen::Vector2d Position(int32_t id) const { return grid_.Center(set_.cell(id)); }

  void AddSums(int32_t id, double sign) {
    ForEachSeen(id, [&](int64_t cell, float c) { sums_[cell] += sign * c; });
  }

  template <typename Fn>
  void ForEachSeen(int32_t id, Fn&& fn) const {
    const int64_t station = set_.cell(id);
    const int64_t width = grid_.frame.width;
    for (const VisibilityRun& run : set_.Runs(id)) {
      const float* c = model_.Row(run.dy) + run.x0 + model_.reach();
      const int64_t first = station + run.dy * width + run.x0;
      for (int i = 0; i < run.length; ++i) fn(first + i, c[i]);
    }
  }

  // The cells whose coverage min(Σ c, R δ²) drops without the stations `gone`, each with the lines
  // a replacement must bring there, the neediest first.
  void CriticalCells(std::initializer_list<int32_t> gone) {
    critical_.clear();
    touched_.clear();
    for (int32_t id : gone) {
      ForEachSeen(id, [&](int64_t cell, float c) {
        if (scratch_[cell] == 0) touched_.push_back(cell);
        scratch_[cell] += c;
      });
    }
    const double target = model_.target();
    for (int64_t cell : touched_) {
      const double before = std::min(sums_[cell], target);
      const double left = sums_[cell] - scratch_[cell];
      if (std::min(left, target) < before - kLossShare * target) {
        critical_.push_back({cell, before - kLossShare * target - left});
      }
      scratch_[cell] = 0;
    }
    std::sort(critical_.begin(), critical_.end(), [](const auto& a, const auto& b) {
      return std::tie(b.second, a.first) < std::tie(a.second, b.first);
    });
  }

  // Station pairs (positions in the sequence) at most swap_pair_distance_m apart, nearest first.
  std::vector<std::tuple<double, int, int>> Pairs() const {
    std::vector<std::tuple<double, int, int>> pairs;
    for (size_t i = 0; i < stations_.size(); ++i) {
      for (size_t j = i + 1; j < stations_.size(); ++j) {
        const double d = (Position(stations_[i]) - Position(stations_[j])).norm();
        if (d <= options_.swap_pair_distance_m) {
          pairs.emplace_back(d, static_cast<int>(i), static_cast<int>(j));
        }
      }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
  }

  // Replaces the stations at positions i < j by one candidate near them, if both constraints
  // hold after.
  bool TrySwap(int i, int j) {
    const int32_t a = stations_[i], b = stations_[j];
    CriticalCells({a, b});
    const Eigen::Vector2d pa = Position(a), pb = Position(b);
    const Eigen::Vector2d mid = 0.5 * (pa + pb);
    const double radius = 0.5 * (pa - pb).norm() + options_.swap_margin_m;
    const GridFrame& f = grid_.frame;
    const int r = static_cast<int>(std::ceil(radius / f.resolution));
    const int mid_col = f.ColumnOf(mid.x()), mid_row = f.RowOf(mid.y());
    int replays = 0;
    for (int row = std::max(0, mid_row - r); row <= std::min(f.height - 1, mid_row + r); ++row) {
      for (int col = std::max(0, mid_col - r); col <= std::min(f.width - 1, mid_col + r); ++col) {
        const int32_t p = candidate_of_cell_[grid_.Index(col, row)];
        if (p < 0 || is_station_[p] || (Position(p) - mid).norm() > radius) continue;
        if (!Covers(p)) continue;
        std::vector<int32_t> order = stations_;
        order.erase(order.begin() + j);
        order[i] = p;
        if (!SatisfiesOverlap(grid_, model_, set_, order, options_.overlap)) {
          if (++replays >= kReplaysPerPair) return false;
          continue;
        }
        AddSums(a, -1);
        AddSums(b, -1);
        AddSums(p, 1);
        is_station_[a] = is_station_[b] = false;
        is_station_[p] = true;
        stations_ = std::move(order);
        return true;
      }
    }
    return false;
  }

  // Whether candidate p brings every critical cell what it needs.
  bool Covers(int32_t p) const {
    const int64_t station = set_.cell(p);
    const absl::Span<const VisibilityRun> runs = set_.Runs(p);
    for (const auto& [cell, need] : critical_) {
      if (CoverageAt(grid_, model_, station, runs, cell) < need) return false;
    }
    return true;
  }

  const PlanGrid& grid_;
  const CoverageModel& model_;
  const VisibilitySet& set_;
  const ScanplanOptions& options_;
  std::vector<int32_t> stations_;
  std::vector<double> sums_;  // Σ c per cell over the stations, uncapped
  std::vector<double> scratch_;
  std::vector<int64_t> touched_;
  std::vector<std::pair<int64_t, double>> critical_;
  std::vector<int32_t> candidate_of_cell_;
  std::vector<bool> is_station_;
};

}  // namespace

absl::StatusOr<ReductionResult> ReduceStations(const PlanGrid& grid, const CoverageModel& model,
                                               const VisibilitySet& candidates,
                                               const ScanplanOptions& options,
                                               std::vector<int32_t> stations,
                                               const PlanMonitor& monitor) {
  Reducer reducer(grid, model, candidates, options, std::move(stations));
  ReductionResult result;
  for (int round = 0; round < options.reduction_rounds; ++round) {
    absl::StatusOr<int> removed = reducer.RemovalPass(monitor);
    if (!removed.ok()) return removed.status();
    absl::StatusOr<int> swaps = reducer.SwapPass(monitor);
    if (!swaps.ok()) return swaps.status();
    result.removed += *removed;
    result.swaps += *swaps;
    if (*removed == 0 && *swaps == 0) break;
  }
  result.stations = reducer.stations();
  return result;
}

}  // namespace scanforge
