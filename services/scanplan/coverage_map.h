#ifndef SCANFORGE_SERVICES_SCANPLAN_COVERAGE_MAP_H_
#define SCANFORGE_SERVICES_SCANPLAN_COVERAGE_MAP_H_

#include <string>

#include "absl/status/statusor.h"
#include "services/scanplan/scan_planner.h"

namespace scanforge {

// coverage.png: the cumulative coverage g of the plan's stations (as the thesis's Fig. 6.9: white
// where a cell has its R δ² lines, towards red the fewer it has, full red for none), the segments
// in black, no floor in grey; the route drawn between the stations and each station numbered.
// Each cell is `pixels_per_cell` pixels (lowered until the map fits 8192 pixels), with the common
// map layout: legend to the right, scale bar below.
absl::StatusOr<std::string> RenderCoverageMap(const ScanPlan& plan, int pixels_per_cell = 4);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_COVERAGE_MAP_H_
