// Any bytes through the inputs users hand the scan planner: plan.json, a DXF, a stations file.
// Errors are expected; crashes and hangs are not. A plan that reads is also rasterised at a coarse
// cell, which must not misbehave either.
#include <cstddef>
#include <cstdint>
#include <string>

#include "services/scanplan/placement_evaluation.h"
#include "services/scanplan/plan_grid.h"
#include "services/scanplan/plan_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const char* name : {"plan.json", "plan.dxf"}) {
    absl::StatusOr<scanforge::FloorPlan> plan = scanforge::ReadPlan(name, text, "*");
    if (plan.ok()) (void)scanforge::BuildPlanGrid(*plan, 2.0);
  }
  (void)scanforge::ParseStations("stations.csv", text);
  (void)scanforge::ParseStations("stations.json", text);
  return 0;
}
