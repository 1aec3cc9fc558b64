#include "services/scanplan/scan_planner.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>

#include "absl/strings/str_cat.h"
#include "services/scanplan/coverage_state.h"
#include "services/scanplan/sequence_replay.h"
#include "services/scanplan/station_reduction.h"
#include "services/scanplan/visibility.h"
#include "services/scanplan/walking_route.h"

namespace scanforge {
namespace {

class PhaseClock {
 public:
  explicit PhaseClock(ScanPlan& plan) : plan_(plan), start_(std::chrono::steady_clock::now()) {}
  void End(const std::string& name) {
    const auto now = std::chrono::steady_clock::now();
    plan_.phases.push_back({name, std::chrono::duration<double>(now - start_).count()});
    start_ = now;
  }

 private:
  ScanPlan& plan_;
  std::chrono::steady_clock::time_point start_;
};

std::vector<int64_t> CandidateCells(const PlanGrid& grid) {
  return std::vector<int64_t>(grid.candidates.begin(), grid.candidates.end());
}

// Marks the floor cells any candidate sees.
void MarkCoverable(const VisibilitySet& set, const PlanGrid& grid, ScanPlan& out) {
  out.coverable.assign(static_cast<size_t>(grid.frame.cells()), 0);
  for (size_t i = 0; i < set.size(); ++i) {
    for (const VisibilityRun& run : set.Runs(i)) {
      std::memset(out.coverable.data() + set.cell(i) + run.dy * int64_t{grid.frame.width} + run.x0,
                  1, run.length);
    }
  }
  out.coverable_cells = std::count(out.coverable.begin(), out.coverable.end(), 1);
}

// The coverage the final sequence gives, and its uncovered regions.
void Finish(const CoverageState& state, ScanPlan& out) {
  const PlanGrid& g = out.grid;
  const size_t n = static_cast<size_t>(g.frame.cells());
  out.lines.assign(n, 0);
  out.covered_cells = 0;
  for (size_t c = 0; c < n; ++c) {
    if (!g.Is(c, kFloorCell)) continue;
    out.lines[c] = state.lines(c);
    out.covered_cells += state.covered(c);
  }
  std::vector<uint8_t> seen(n, 0);
  const int w = g.frame.width, h = g.frame.height;
  for (size_t start = 0; start < n; ++start) {
    if (seen[start] || !g.Is(start, kFloorCell) || state.covered(start)) continue;
    UncoveredRegion region{g.Col(start), g.Row(start), g.Col(start), g.Row(start), 0, false};
    std::deque<int64_t> queue = {static_cast<int64_t>(start)};
    seen[start] = 1;
    while (!queue.empty()) {
      const int64_t c = queue.front();
      queue.pop_front();
      const int col = g.Col(c), row = g.Row(c);
      ++region.cells;
      region.coverable = region.coverable || out.coverable[c];
      region.min_col = std::min(region.min_col, col);
      region.max_col = std::max(region.max_col, col);
      region.min_row = std::min(region.min_row, row);
      region.max_row = std::max(region.max_row, row);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (col + dx < 0 || col + dx >= w || row + dy < 0 || row + dy >= h) continue;
          const int64_t next = c + int64_t{dy} * w + dx;
          if (seen[next] || !g.Is(next, kFloorCell) || state.covered(next)) continue;
          seen[next] = 1;
          queue.push_back(next);
        }
      }
    }
    out.uncovered.push_back(region);
  }
  std::stable_sort(
      out.uncovered.begin(), out.uncovered.end(),
      [](const UncoveredRegion& a, const UncoveredRegion& b) { return a.cells > b.cells; });
}

// What planning and evaluation start with: the grid, and every candidate's visibility (which
// also says which cells any station could cover).
absl::StatusOr<VisibilitySet> PrepareCandidates(const FloorPlan& plan,
                                                const ScanplanOptions& options,
                                                const CoverageModel& model,
                                                const PlanMonitor& monitor, PhaseClock& clock,
                                                ScanPlan& out) {
  monitor.Progress("grid", 0);
  absl::StatusOr<PlanGrid> grid = BuildPlanGrid(plan, options.cell);
  if (!grid.ok()) return grid.status();
  out.grid = *std::move(grid);
  out.target = model.target();
  clock.End("grid");
  monitor.Progress("visibility", 0, absl::StrCat(out.grid.candidates.size(), " candidates"));
  absl::StatusOr<VisibilitySet> set =
      VisibilitySet::Compute(out.grid, model, CandidateCells(out.grid), options.threads);
  if (!set.ok()) return set.status();
  out.visible_runs = set->run_count();
  out.visibility_mib = set->MiB();
  MarkCoverable(*set, out.grid, out);
  clock.End("visibility");
  if (absl::Status s = monitor.CheckStop(); !s.ok()) return s;
  return set;
}

void SetStations(const VisibilitySet& set, const std::vector<int32_t>& ids,
                 const SequenceReplay& replay, ScanPlan& out) {
  out.stations.clear();
  for (size_t k = 0; k < ids.size(); ++k) {
    PlannedStation s;
    s.cell = set.cell(ids[k]);
    const Eigen::Vector2d p = out.grid.Center(s.cell);
    s.x = s.given_x = p.x();
    s.y = s.given_y = p.y();
    s.gain = replay.gains[k];
    s.overlap = replay.overlaps[k];
    out.stations.push_back(std::move(s));
  }
}

}  // namespace

absl::StatusOr<ScanPlan> PlanScanStations(const FloorPlan& plan, const ScanplanOptions& options,
                                          const PlanMonitor& monitor, GreedySearch search) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  ScanPlan out;
  PhaseClock clock(out);
  const CoverageModel model(options);
  absl::StatusOr<VisibilitySet> set = PrepareCandidates(plan, options, model, monitor, clock, out);
  if (!set.ok()) return set.status();

  CoverageState greedy_state(out.grid, model);
  absl::StatusOr<GreedyResult> greedy = RunGreedy(out.grid, model, *set, options.overlap, search,
                                                  options.threads, greedy_state, monitor);
  if (!greedy.ok()) return greedy.status();
  out.gain_evaluations = greedy->evaluations;
  out.stations_greedy = static_cast<int>(greedy->stations.size());
  clock.End("greedy");

  std::vector<int32_t> stations = greedy->stations;
  if (options.reduce) {
    absl::StatusOr<ReductionResult> reduced =
        ReduceStations(out.grid, model, *set, options, stations, monitor);
    if (!reduced.ok()) return reduced.status();
    stations = reduced->stations;
    out.removed = reduced->removed;
    out.swaps = reduced->swaps;
    clock.End("reduce");
  }
  out.stations_reduced = static_cast<int>(stations.size());

  if (options.route && !stations.empty()) {
    absl::StatusOr<WalkingRoute> route =
        PlanWalkingRoute(out.grid, model, *set, stations, options.overlap, options.route_passes,
                         options.threads, monitor);
    if (!route.ok()) return route.status();
    stations = route->stations;
    out.route_length_m = route->length_m;
    out.greedy_order_length_m = route->original_length_m;
    out.unconnected_pairs = route->unconnected_pairs;
    clock.End("route");
  } else if (!stations.empty()) {
    std::vector<int64_t> cells;
    for (int32_t id : stations) cells.push_back(set->cell(id));
    absl::StatusOr<StationDistances> d = WalkingDistances(out.grid, cells, options.threads);
    if (!d.ok()) return d.status();
    std::vector<int> order(stations.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    out.route_length_m = out.greedy_order_length_m = RouteLength(*d, order);
    out.unconnected_pairs = d->unconnected_pairs;
    clock.End("route");
  }

  CoverageState state(out.grid, model);
  const SequenceReplay replay = ReplaySequence(*set, stations, options.overlap, false, state);
  SetStations(*set, stations, replay, out);
  Finish(state, out);
  clock.End("coverage");
  return out;
}

absl::StatusOr<ScanPlan> EvaluatePlacement(const FloorPlan& plan,
                                           const std::vector<ManualStation>& manual,
                                           const ScanplanOptions& options,
                                           const PlanMonitor& monitor) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  ScanPlan out;
  out.evaluation = true;
  PhaseClock clock(out);
  const CoverageModel model(options);
  absl::StatusOr<VisibilitySet> candidates =
      PrepareCandidates(plan, options, model, monitor, clock, out);
  if (!candidates.ok()) return candidates.status();

  const GridFrame& f = out.grid.frame;
  std::vector<int64_t> cells;
  for (const ManualStation& m : manual) {
    PlannedStation s;
    s.given_x = s.x = m.x;
    s.given_y = s.y = m.y;
    const int col = f.ColumnOf(m.x), row = f.RowOf(m.y);
    if (!f.Contains(col, row)) {
      s.violations.push_back("position: off the plan");
    } else {
      s.cell = out.grid.Index(col, row);
      s.x = f.CenterX(col);
      s.y = f.CenterY(row);
      if (std::string problem = PositionProblem(out.grid, s.cell); !problem.empty()) {
        s.violations.push_back(absl::StrCat("position: ", problem));
      }
      cells.push_back(s.cell);
    }
    out.stations.push_back(std::move(s));
  }
  absl::StatusOr<VisibilitySet> placed =
      VisibilitySet::Compute(out.grid, model, cells, options.threads);
  if (!placed.ok()) return placed.status();
  CoverageState state(out.grid, model);
  size_t k = 0;
  bool first = true;
  for (PlannedStation& s : out.stations) {
    if (s.cell < 0) continue;
    const double total = placed->Total(k);
    if (!first) {
      s.overlap = total > 0 ? state.Evaluate(s.cell, placed->Runs(k)).overlap_lines / total : 0;
      if (s.overlap < options.overlap) s.violations.push_back("overlap");
    }
    s.gain = state.Add(s.cell, placed->Runs(k));
    if (!(s.gain > 0)) s.violations.push_back("useless");
    first = false;
    ++k;
  }
  out.stations_greedy = out.stations_reduced = static_cast<int>(out.stations.size());
  std::vector<int64_t> walk_cells;
  for (const PlannedStation& s : out.stations) {
    if (s.cell >= 0) walk_cells.push_back(s.cell);
  }
  absl::StatusOr<StationDistances> d = WalkingDistances(out.grid, walk_cells, options.threads);
  if (!d.ok()) return d.status();
  std::vector<int> order(walk_cells.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  out.route_length_m = out.greedy_order_length_m = RouteLength(*d, order);
  out.unconnected_pairs = d->unconnected_pairs;
  Finish(state, out);
  clock.End("evaluate");
  if (absl::Status s = monitor.CheckStop(); !s.ok()) return s;
  return out;
}

}  // namespace scanforge
