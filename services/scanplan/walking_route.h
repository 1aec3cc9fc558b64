#ifndef SCANFORGE_SERVICES_SCANPLAN_WALKING_ROUTE_H_
#define SCANFORGE_SERVICES_SCANPLAN_WALKING_ROUTE_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "services/scanplan/plan_monitor.h"
#include "services/scanplan/visibility.h"

namespace scanforge {

// Walking distances between stations (m): over the free floor cells (8-connected, no corner
// cutting past a wall, a chamfer 5-7 metric: within 2 % of Euclidean lengths), the straight line
// where no free path joins two stations.
struct StationDistances {
  int n = 0;
  std::vector<double> metres;  // n × n
  int64_t unconnected_pairs = 0;
  double operator()(int i, int j) const { return metres[static_cast<size_t>(i) * n + j]; }
};

absl::StatusOr<StationDistances> WalkingDistances(const PlanGrid& grid,
                                                  const std::vector<int64_t>& cells, int threads);

// Length (m) of walking the stations in order (an open path).
double RouteLength(const StationDistances& distances, const std::vector<int>& order);

struct WalkingRoute {
  std::vector<int32_t> stations;  // the same stations, in walking order
  double length_m = 0;
  double original_length_m = 0;  // along the order given
  int64_t unconnected_pairs = 0;
};

// Re-orders `stations` (indices into `set`, a sequence satisfying (6.3)) into a short walk that
// still satisfies the overlap constraint at every step: from the sequence's first station, always
// the nearest station that overlaps the ones already scanned by τ (the earliest unscanned
// station of the given sequence always does, so the walk never sticks), then 2-opt reversals and
// single relocations that shorten it, each kept only if the constraint still holds. `passes`
// bounds the improvement passes.
absl::StatusOr<WalkingRoute> PlanWalkingRoute(const PlanGrid& grid, const CoverageModel& model,
                                              const VisibilitySet& set,
                                              const std::vector<int32_t>& stations, double tau,
                                              int passes, int threads,
                                              const PlanMonitor& monitor = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_WALKING_ROUTE_H_
