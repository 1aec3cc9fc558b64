#include "services/scanplan/stations_writer.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/formats/dxf/dxf_drawing.h"

namespace scanforge {
namespace {

constexpr char kStationsLayer[] = "SCAN_STATIONS";

// Numbers as a person would type them: no trailing zeros, all the digits a coordinate has.
std::string Number(double v) { return absl::StrFormat("%.10g", v); }

}  // namespace

std::string StationsJson(const ScanPlan& plan, const ScanplanOptions& o) {
  std::string out = absl::StrCat(
      "{\"params\": {\"cell\": ", Number(o.cell), ", \"lines_per_m2\": ", Number(o.lines_per_m2),
      ", \"overlap\": ", Number(o.overlap), ", \"scanner_height\": ", Number(o.scanner_height),
      ", \"resolution_mrad\": ", Number(o.resolution_mrad),
      ", \"min_range\": ", Number(o.min_range), ", \"max_range\": ", Number(o.max_range),
      ", \"max_incidence_deg\": ", Number(o.max_incidence_deg),
      ", \"min_incidence_deg\": ", Number(o.min_incidence_deg), "},\n \"stations\": [");
  for (size_t k = 0; k < plan.stations.size(); ++k) {
    absl::StrAppend(&out, k == 0 ? "" : ",", "\n  {\"order\": ", k + 1,
                    ", \"x\": ", Number(plan.stations[k].x),
                    ", \"y\": ", Number(plan.stations[k].y), "}");
  }
  const int64_t cells = plan.grid.floor_cells;
  const double fraction = cells > 0 ? static_cast<double>(plan.covered_cells) / cells : 0;
  absl::StrAppend(&out, plan.stations.empty() ? "" : "\n ",
                  "],\n \"coverage\": {\"cells\": ", cells, ", \"covered\": ", plan.covered_cells,
                  ", \"fraction\": ", absl::StrFormat("%.4f", fraction), "}}\n");
  return out;
}

std::string StationsCsv(const ScanPlan& plan) {
  std::string out = "order,x,y\n";
  for (size_t k = 0; k < plan.stations.size(); ++k) {
    absl::StrAppend(&out, k + 1, ",", Number(plan.stations[k].x), ",", Number(plan.stations[k].y),
                    "\n");
  }
  return out;
}

absl::Status WriteStationsDxf(const ScanPlan& plan, const std::string& path) {
  DxfDrawing dxf;
  dxf.AddLayer(kStationsLayer, 1);  // red
  const double text_height = std::max(0.25, plan.grid.frame.resolution);
  for (size_t k = 0; k < plan.stations.size(); ++k) {
    const Eigen::Vector2d at(plan.stations[k].x, plan.stations[k].y);
    dxf.AddPoint(kStationsLayer, at);
    dxf.AddText(kStationsLayer, at + Eigen::Vector2d(0.2, 0.2), text_height, absl::StrCat(k + 1));
  }
  return dxf.Write(path);
}

}  // namespace scanforge
