#ifndef SCANFORGE_SERVICES_SCANPLAN_SCAN_PLANNER_H_
#define SCANFORGE_SERVICES_SCANPLAN_SCAN_PLANNER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "services/scanplan/floor_plan.h"
#include "services/scanplan/greedy_planner.h"
#include "services/scanplan/placement_evaluation.h"
#include "services/scanplan/plan_grid.h"
#include "services/scanplan/plan_monitor.h"
#include "services/scanplan/scanplan_options.h"

namespace scanforge {

struct PlannedStation {
  int64_t cell = -1;  // -1: off the grid (a manual station outside the plan)
  double x = 0;       // the cell's centre, where the scanner stands
  double y = 0;
  double given_x = 0;  // as a manual placement gave it
  double given_y = 0;
  double gain = 0;                      // lines it adds (6.12, 6.13)
  double overlap = 1;                   // (6.3) with the stations before it
  std::vector<std::string> violations;  // "position: ...", "overlap", "useless"
};

// An 8-connected patch of floor cells below R δ², in cells of the grid.
struct UncoveredRegion {
  int min_col = 0, min_row = 0, max_col = 0, max_row = 0;
  int64_t cells = 0;
  bool coverable = false;  // some candidate position sees part of it
};

struct PlanPhase {
  std::string name;
  double seconds = 0;
};

// A planned (or evaluated) placement and the coverage it gives.
struct ScanPlan {
  bool evaluation = false;
  PlanGrid grid;
  double target = 0;                     // R δ²
  std::vector<float> lines;              // g: the cumulative lines per cell, capped at R δ²
  std::vector<uint8_t> coverable;        // 1 for floor cells some candidate sees
  std::vector<PlannedStation> stations;  // in the delivered order
  int64_t coverable_cells = 0;
  int64_t covered_cells = 0;
  int64_t visible_runs = 0;
  double visibility_mib = 0;
  int64_t gain_evaluations = 0;
  int stations_greedy = 0;
  int stations_reduced = 0;
  int removed = 0;
  int swaps = 0;
  double route_length_m = 0;         // along the delivered order
  double greedy_order_length_m = 0;  // along the greedy's order (the reduced set's, if reduced)
  int64_t unconnected_pairs = 0;     // station pairs no free path joins
  std::vector<UncoveredRegion> uncovered;  // largest first
  std::vector<PlanPhase> phases;
};

// Plans the stations of `plan` (§6.3 and beyond): grid, visibility of every candidate, the greedy
// (`search`), the reduction and the walking route as `options` ask.
absl::StatusOr<ScanPlan> PlanScanStations(const FloorPlan& plan, const ScanplanOptions& options,
                                          const PlanMonitor& monitor = {},
                                          GreedySearch search = GreedySearch::kLazy);

// Evaluates a manual placement on `plan` (thesis Figs. 6.9, 6.10, 6.14): each station snapped to
// its cell's centre, the cumulative coverage in the given order, each station's overlap with the
// ones before it, and what fails where.
absl::StatusOr<ScanPlan> EvaluatePlacement(const FloorPlan& plan,
                                           const std::vector<ManualStation>& stations,
                                           const ScanplanOptions& options,
                                           const PlanMonitor& monitor = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_SCAN_PLANNER_H_
