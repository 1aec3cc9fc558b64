#ifndef SCANFORGE_SERVICES_SCANPLAN_PLACEMENT_EVALUATION_H_
#define SCANFORGE_SERVICES_SCANPLAN_PLACEMENT_EVALUATION_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "services/scanplan/plan_grid.h"

namespace scanforge {

// A station of a manual placement, in the order the technicians would scan.
struct ManualStation {
  int order = 0;
  double x = 0;
  double y = 0;
};

// stations.json ({"stations": [{"order": 1, "x": .., "y": ..}, ...]}, as the planner writes it,
// or a bare array of those or of [x, y]) or CSV ("x,y" or "order,x,y" a line, an optional header,
// '#' comments). `name` ending in .json or .csv picks the reader, otherwise the content does.
// Stations are sorted by order (the file's order where none is given). InvalidArgument naming the
// line or the entry at fault.
absl::StatusOr<std::vector<ManualStation>> ParseStations(absl::string_view name,
                                                         absl::string_view bytes);

// What is wrong with standing at `cell` (empty: nothing): off the floor, inside a solid, on a
// segment or closer than one cell to one.
std::string PositionProblem(const PlanGrid& grid, int64_t cell);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_PLACEMENT_EVALUATION_H_
