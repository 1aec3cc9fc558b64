#ifndef SCANFORGE_SERVICES_SCANPLAN_FLOOR_PLAN_H_
#define SCANFORGE_SERVICES_SCANPLAN_FLOOR_PLAN_H_

#include <string>
#include <vector>

#include "Eigen/Core"

namespace scanforge {

using Polygon2d = std::vector<Eigen::Vector2d>;

// A segment γ = (P_h, P_{h+1}) of the plan: a wall or any element taller than the scanner, which
// occludes (6.7) and which no station may stand on or next to.
struct PlanSegment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

// What a plan file says, in metres on the plan's own xy frame.
struct FloorPlan {
  std::vector<PlanSegment> segments;
  // Closed polylines and circles (racks, columns): their edges are segments too, and their inside
  // is neither floor to cover nor a place for a station.
  std::vector<Polygon2d> solids;
  // The outline of the floor to cover; empty: the region the outer walls enclose.
  Polygon2d floor;
  std::string format;      // "dxf" or "json"
  std::string layer_used;  // the DXF layer read, "*" for all; empty for JSON
  std::vector<std::string> warnings;
};

// Even-odd test of `p` against the closed polygon `polygon`.
bool InsidePolygon(const Polygon2d& polygon, const Eigen::Vector2d& p);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_FLOOR_PLAN_H_
