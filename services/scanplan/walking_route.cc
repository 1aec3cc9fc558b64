#include "services/scanplan/walking_route.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "common/util/parallel_for.h"
#include "services/scanplan/sequence_replay.h"

namespace scanforge {
namespace {

constexpr int32_t kStraight = 5;  // chamfer weights: a cell's side and its diagonal
constexpr int32_t kDiagonal = 7;
constexpr int32_t kUnreached = std::numeric_limits<int32_t>::max();

bool Walkable(const PlanGrid& g, int64_t c) {
  return g.Is(c, kFloorCell) && !g.Is(c, kSegmentCell | kSolidCell);
}

// Dial's bucket queue from `source` over the walkable cells: distances in fifths of a cell.
void ChamferDistances(const PlanGrid& g, int64_t source, std::vector<int32_t>& dist,
                      std::vector<std::vector<int64_t>>& buckets) {
  std::fill(dist.begin(), dist.end(), kUnreached);
  for (std::vector<int64_t>& b : buckets) b.clear();
  const int w = g.frame.width, h = g.frame.height;
  dist[source] = 0;
  buckets[0].push_back(source);
  size_t pending = 1;
  for (int32_t d = 0; pending > 0; ++d) {
    std::vector<int64_t>& bucket = buckets[d % buckets.size()];
    for (size_t k = 0; k < bucket.size(); ++k) {
      const int64_t c = bucket[k];
      --pending;
      if (dist[c] != d) continue;
      const int col = g.Col(c), row = g.Row(c);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || col + dx < 0 || col + dx >= w || row + dy < 0 ||
              row + dy >= h) {
            continue;
          }
          const int64_t n = c + int64_t{dy} * w + dx;
          if (!Walkable(g, n)) continue;
          // A diagonal step needs both cells beside it free: no cutting a wall's corner.
          if (dx != 0 && dy != 0 && (!Walkable(g, c + dx) || !Walkable(g, c + int64_t{dy} * w))) {
            continue;
          }
          const int32_t nd = d + (dx != 0 && dy != 0 ? kDiagonal : kStraight);
          if (nd < dist[n]) {
            dist[n] = nd;
            buckets[nd % buckets.size()].push_back(n);
            ++pending;
          }
        }
      }
    }
    bucket.clear();
  }
}

}  // namespace

absl::StatusOr<StationDistances> WalkingDistances(const PlanGrid& grid,
                                                  const std::vector<int64_t>& cells, int threads) {
  StationDistances out;
  out.n = static_cast<int>(cells.size());
  out.metres.assign(cells.size() * cells.size(), 0);
  const double step = grid.frame.resolution / kStraight;
  std::vector<int64_t> unconnected(cells.size(), 0);
  absl::Status status = ParallelFor(cells.size(), threads, [&](size_t i) {
    std::vector<int32_t> dist(static_cast<size_t>(grid.frame.cells()));
    std::vector<std::vector<int64_t>> buckets(kDiagonal + 1);
    ChamferDistances(grid, cells[i], dist, buckets);
    for (size_t j = 0; j < cells.size(); ++j) {
      double& m = out.metres[i * cells.size() + j];
      if (dist[cells[j]] != kUnreached) {
        m = dist[cells[j]] * step;
      } else {
        m = (grid.Center(cells[i]) - grid.Center(cells[j])).norm();
        unconnected[i] += j > i;
      }
    }
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  out.unconnected_pairs = std::accumulate(unconnected.begin(), unconnected.end(), int64_t{0});
  return out;
}

double RouteLength(const StationDistances& d, const std::vector<int>& order) {
  double length = 0;
  for (size_t k = 1; k < order.size(); ++k) length += d(order[k - 1], order[k]);
  return length;
}

absl::StatusOr<WalkingRoute> PlanWalkingRoute(const PlanGrid& grid, const CoverageModel& model,
                                              const VisibilitySet& set,
                                              const std::vector<int32_t>& stations, double tau,
                                              int passes, int threads, const PlanMonitor& monitor) {
  const int n = static_cast<int>(stations.size());
  std::vector<int64_t> cells;
  for (int32_t id : stations) cells.push_back(set.cell(id));
  absl::StatusOr<StationDistances> d = WalkingDistances(grid, cells, threads);
  if (!d.ok()) return d.status();
  std::vector<int> given(n);
  std::iota(given.begin(), given.end(), 0);
  WalkingRoute route;
  route.original_length_m = RouteLength(*d, given);
  route.unconnected_pairs = d->unconnected_pairs;

  // Nearest feasible station next.
  std::vector<int> order = {0};
  std::vector<bool> done(n, false);
  done[0] = true;
  CoverageState state(grid, model);
  if (n > 0) state.Add(set.cell(stations[0]), set.Runs(stations[0]));
  std::vector<int> by_distance;
  while (static_cast<int>(order.size()) < n) {
    if (absl::Status s = monitor.CheckStop(); !s.ok()) return s;
    const int last = order.back();
    by_distance.clear();
    for (int j = 0; j < n; ++j) {
      if (!done[j]) by_distance.push_back(j);
    }
    std::sort(by_distance.begin(), by_distance.end(), [&](int a, int b) {
      return (*d)(last, a) < (*d)(last, b) || ((*d)(last, a) == (*d)(last, b) && a < b);
    });
    int next = -1;
    for (int j : by_distance) {
      const int32_t id = stations[j];
      if (state.Evaluate(set.cell(id), set.Runs(id)).overlap_lines >= tau * set.Total(id)) {
        next = j;
        break;
      }
    }
    // Cannot happen for a feasible sequence (the earliest unscanned station fits), but a float
    // tie at τ must not stall the walk.
    if (next < 0) next = *std::min_element(by_distance.begin(), by_distance.end());
    done[next] = true;
    order.push_back(next);
    state.Add(set.cell(stations[next]), set.Runs(stations[next]));
  }

  const auto as_ids = [&](const std::vector<int>& o) {
    std::vector<int32_t> ids;
    for (int k : o) ids.push_back(stations[k]);
    return ids;
  };
  const auto feasible = [&](const std::vector<int>& o) {
    return SatisfiesOverlap(grid, model, set, as_ids(o), tau);
  };
  for (int pass = 0; pass < passes; ++pass) {
    if (absl::Status s = monitor.CheckStop(); !s.ok()) return s;
    bool improved = false;
    // 2-opt: reverse order[i..j].
    for (int i = 1; i + 1 < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const double before =
            (*d)(order[i - 1], order[i]) + (j + 1 < n ? (*d)(order[j], order[j + 1]) : 0);
        const double after =
            (*d)(order[i - 1], order[j]) + (j + 1 < n ? (*d)(order[i], order[j + 1]) : 0);
        if (after >= before - 1e-9) continue;
        std::vector<int> trial = order;
        std::reverse(trial.begin() + i, trial.begin() + j + 1);
        if (!feasible(trial)) continue;
        order = std::move(trial);
        improved = true;
      }
    }
    // Relocation: move order[i] to between order[j - 1] and order[j].
    for (int i = 1; i < n; ++i) {
      for (int j = 1; j <= n; ++j) {
        if (j == i || j == i + 1) continue;
        const int v = order[i];
        const double removed = (*d)(order[i - 1], v) + (i + 1 < n ? (*d)(v, order[i + 1]) : 0) -
                               (i + 1 < n ? (*d)(order[i - 1], order[i + 1]) : 0);
        const double added = (*d)(order[j - 1], v) + (j < n ? (*d)(v, order[j]) : 0) -
                             (j < n ? (*d)(order[j - 1], order[j]) : 0);
        if (added >= removed - 1e-9) continue;
        std::vector<int> trial = order;
        trial.erase(trial.begin() + i);
        trial.insert(trial.begin() + (j > i ? j - 1 : j), v);
        if (!feasible(trial)) continue;
        order = std::move(trial);
        improved = true;
      }
    }
    if (!improved) break;
  }
  route.stations = as_ids(order);
  route.length_m = RouteLength(*d, order);
  return route;
}

}  // namespace scanforge
