#ifndef SCANFORGE_TOOLS_SIMULATE_FLOOR_PLAN_H_
#define SCANFORGE_TOOLS_SIMULATE_FLOOR_PLAN_H_

#include <string>

#include "absl/status/status.h"
#include "tools/simulate/warehouse.h"

namespace scanforge::simulate {

// floor_plan.json: what a floor-plan extraction (thesis §4) should find. Key points (the hall's
// inner corners, column centres), every footprint as an obstacle polygon with its label, height
// range and whether it is solid, and the floor's features (sections, ramp, gutter, joints,
// bumps) so an evaluation can look at each.
absl::Status WriteFloorPlan(const Warehouse& warehouse, const std::string& path);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_FLOOR_PLAN_H_
