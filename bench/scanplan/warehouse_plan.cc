#include "bench/scanplan/warehouse_plan.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace scanforge {
namespace {

constexpr double kRackDepth = 2.4;  // back-to-back pallet racks
constexpr double kAisles[2] = {3.2, 3.8};
constexpr double kCrossAisle = 4.0;
constexpr double kBlockLength = 40.0;
constexpr double kStaging = 15.0;  // behind the docks
constexpr double kColumnPitch = 12.0;
constexpr double kColumn = 0.5;
constexpr double kDockWidth = 3.5;
constexpr double kDockDepth = 3.0;
constexpr double kDockPitch = 6.0;
constexpr double kDoor = 1.2;

Polygon2d Box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

void AddWall(FloorPlan& plan, double x0, double y0, double x1, double y1) {
  plan.segments.push_back({{x0, y0}, {x1, y1}});
}

void AddSolid(FloorPlan& plan, const Polygon2d& solid) {
  for (size_t i = 0; i < solid.size(); ++i) {
    plan.segments.push_back({solid[i], solid[(i + 1) % solid.size()]});
  }
  plan.solids.push_back(solid);
}

bool Overlaps(const Polygon2d& a, double x0, double y0, double x1, double y1, double gap) {
  return a[0].x() < x1 + gap && a[1].x() > x0 - gap && a[0].y() < y1 + gap && a[2].y() > y0 - gap;
}

}  // namespace

FloorPlan SyntheticWarehouse(double area_m2) {
  FloorPlan plan;
  plan.format = "json";
  const double width = std::sqrt(area_m2 * 1.6);
  const double depth = area_m2 / width;

  // South wall with dock recesses, then the other three walls.
  double x = 0;
  const int docks = static_cast<int>((width * 0.5) / kDockPitch);
  const double dock_start = width * 0.25;
  for (int d = 0; d < docks; ++d) {
    const double x0 = dock_start + d * kDockPitch;
    AddWall(plan, x, 0, x0, 0);
    AddWall(plan, x0, 0, x0, -kDockDepth);
    AddWall(plan, x0, -kDockDepth, x0 + kDockWidth, -kDockDepth);
    AddWall(plan, x0 + kDockWidth, -kDockDepth, x0 + kDockWidth, 0);
    x = x0 + kDockWidth;
  }
  AddWall(plan, x, 0, width, 0);
  AddWall(plan, width, 0, width, depth);
  AddWall(plan, width, depth, 0, depth);
  AddWall(plan, 0, depth, 0, 0);

  // Offices: 30 × 12 m in the north-west corner, three rooms, a door in each wall.
  const double office_w = std::min(30.0, width / 3), office_d = std::min(12.0, depth / 4);
  const double oy = depth - office_d;
  for (int room = 0; room < 3; ++room) {
    const double x0 = room * office_w / 3, x1 = (room + 1) * office_w / 3;
    const double door = 0.5 * (x0 + x1);
    AddWall(plan, x0, oy, door - kDoor / 2, oy);
    AddWall(plan, door + kDoor / 2, oy, x1, oy);
    if (room > 0) {
      AddWall(plan, x0, oy, x0, oy + office_d / 2 - kDoor / 2);
      AddWall(plan, x0, oy + office_d / 2 + kDoor / 2, x0, depth);
    }
  }
  AddWall(plan, office_w, oy, office_w, depth);

  // Rack blocks between the staging area and 6 m short of the north wall (offices aside).
  std::vector<Polygon2d> racks;
  const double rack_y0 = kStaging, rack_y1 = depth - 6;
  const double rack_x0 = 4, rack_x1 = width - 4;
  double y = rack_y0;
  for (int row = 0; y + kRackDepth <= rack_y1; ++row) {
    for (double bx = rack_x0; bx < rack_x1 - 5; bx += kBlockLength + kCrossAisle) {
      const double bx1 = std::min(bx + kBlockLength, rack_x1);
      if (y + kRackDepth > oy - 4 && bx < office_w + 4) continue;  // the offices' corridor
      racks.push_back(Box(bx, y, bx1, y + kRackDepth));
    }
    y += kRackDepth + kAisles[row % 2];
  }
  for (const Polygon2d& rack : racks) AddSolid(plan, rack);

  // Columns where the racks, the offices and the docks leave a metre around them.
  for (double cy = kColumnPitch / 2; cy < depth - 1; cy += kColumnPitch) {
    for (double cx = kColumnPitch; cx < width - 1; cx += kColumnPitch) {
      const double x0 = cx - kColumn / 2, y0 = cy - kColumn / 2;
      const double x1 = cx + kColumn / 2, y1 = cy + kColumn / 2;
      bool clear = !(cx < office_w + 1 && cy > oy - 1);
      for (const Polygon2d& rack : racks) clear = clear && !Overlaps(rack, x0, y0, x1, y1, 1.0);
      if (clear) AddSolid(plan, Box(x0, y0, x1, y1));
    }
  }
  return plan;
}

std::string PlanJson(const FloorPlan& plan) {
  const auto point = [](const Eigen::Vector2d& p) {
    return absl::StrFormat("[%.4f, %.4f]", p.x(), p.y());
  };
  // The solids' edges are written once, as the solids.
  size_t solid_edges = 0;
  for (const Polygon2d& s : plan.solids) solid_edges += s.size();
  std::string out = "{\"segments\": [";
  const size_t walls = plan.segments.size() - solid_edges;
  for (size_t i = 0; i < walls; ++i) {
    absl::StrAppend(&out, i ? ",\n  " : "\n  ", "[", point(plan.segments[i].a), ", ",
                    point(plan.segments[i].b), "]");
  }
  absl::StrAppend(&out, "],\n \"solids\": [");
  for (size_t i = 0; i < plan.solids.size(); ++i) {
    absl::StrAppend(&out, i ? ",\n  [" : "\n  [");
    for (size_t k = 0; k < plan.solids[i].size(); ++k) {
      absl::StrAppend(&out, k ? ", " : "", point(plan.solids[i][k]));
    }
    absl::StrAppend(&out, "]");
  }
  absl::StrAppend(&out, "]}\n");
  return out;
}

}  // namespace scanforge
