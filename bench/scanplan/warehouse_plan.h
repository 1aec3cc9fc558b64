#ifndef SCANFORGE_BENCH_SCANPLAN_WAREHOUSE_PLAN_H_
#define SCANFORGE_BENCH_SCANPLAN_WAREHOUSE_PLAN_H_

#include <string>

#include "services/scanplan/floor_plan.h"

namespace scanforge {

// A synthetic warehouse floor plan of about `area_m2` (the hall, 1.6 times as long as deep):
// outer walls with dock recesses along the south side, a staging area behind the docks, blocks
// of back-to-back rack rows (2.4 m deep) with aisles alternating 3.2 and 3.8 m and cross aisles
// every 40 m, columns on a 12 m grid where the racks leave room, and a block of offices in the
// north-west corner with doors. Racks and columns are solids. The same area always gives the
// same plan.
FloorPlan SyntheticWarehouse(double area_m2);

// The plan as plan.json (segments of walls and offices, "solids" for racks and columns).
std::string PlanJson(const FloorPlan& plan);

}  // namespace scanforge

#endif  // SCANFORGE_BENCH_SCANPLAN_WAREHOUSE_PLAN_H_
