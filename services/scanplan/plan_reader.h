#ifndef SCANFORGE_SERVICES_SCANPLAN_PLAN_READER_H_
#define SCANFORGE_SERVICES_SCANPLAN_PLAN_READER_H_

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "services/scanplan/floor_plan.h"

namespace scanforge {

// A floor plan from a file's bytes: `name` ending in .dxf or .json picks the reader, otherwise
// the content does ('{' opens JSON). `layer` as ScanplanOptions::layer. InvalidArgument naming
// what is wrong: no usable entity, a malformed value, a floor outline of fewer than 3 points.
absl::StatusOr<FloorPlan> ReadPlan(absl::string_view name, absl::string_view bytes,
                                   absl::string_view layer);

// DXF: LINE, LWPOLYLINE and POLYLINE (bulges become arcs), CIRCLE, ARC, outside block
// definitions. Closed polylines and circles are solids, except the closed polyline that holds
// every other entity (the building's outline), whose edges are walls. Only entities on `layer`
// are read when the file has any; otherwise, or for "*", every entity.
absl::StatusOr<FloorPlan> ReadPlanDxf(absl::string_view bytes, absl::string_view layer);

// plan.json: {"segments": [[[x0, y0], [x1, y1]], ...], "floor": [[x, y], ...]}, "floor"
// optional; and, beyond the format, "solids": [[[x, y], ...], ...] (closed outlines of
// racks and columns, as a DXF's closed polylines).
absl::StatusOr<FloorPlan> ParsePlanJson(absl::string_view text);

// What both readers end with: drops zero-length segments, checks coordinates, outline and solids;
// InvalidArgument naming the problem (`source`: "plan.dxf", "plan.json").
absl::Status FinishPlan(FloorPlan& plan, absl::string_view source);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_PLAN_READER_H_
