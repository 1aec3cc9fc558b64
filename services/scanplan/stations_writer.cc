#include "services/scanplan/stations_writer.h"

#include <dxflib/dl_dxf.h>

#include <cmath>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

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
  DL_Dxf dxf;
  const DL_Codes::version version = DL_Codes::AC1015;
  std::unique_ptr<DL_WriterA> w(dxf.out(path.c_str(), version));
  if (w == nullptr) return absl::UnavailableError(absl::StrCat("cannot write ", path));
  // The sections and tables CAD programs expect before the entities.
  dxf.writeHeader(*w);
  w->sectionEnd();
  w->sectionTables();
  dxf.writeVPort(*w);
  w->tableLinetypes(3);
  dxf.writeLinetype(*w, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
  dxf.writeLinetype(*w, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
  dxf.writeLinetype(*w, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  w->tableEnd();
  w->tableLayers(2);
  dxf.writeLayer(*w, DL_LayerData("0", 0),
                 DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
  dxf.writeLayer(*w, DL_LayerData(kStationsLayer, 0),
                 DL_Attributes("", DL_Codes::red, 100, "CONTINUOUS", 1.0));
  w->tableEnd();
  w->tableStyle(1);
  dxf.writeStyle(*w, DL_StyleData("Standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
  w->tableEnd();
  dxf.writeView(*w);
  dxf.writeUcs(*w);
  w->tableAppid(1);
  dxf.writeAppid(*w, "ACAD");
  w->tableEnd();
  dxf.writeDimStyle(*w, 1, 1, 1, 1, 1);
  dxf.writeBlockRecord(*w);
  w->tableEnd();
  w->sectionEnd();
  w->sectionBlocks();
  dxf.writeBlock(*w, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*w, "*Model_Space");
  dxf.writeBlock(*w, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*w, "*Paper_Space");
  w->sectionEnd();
  w->sectionEntities();
  const DL_Attributes on_layer(kStationsLayer, 256, -1, "BYLAYER", 1.0);
  const double text_height = std::max(0.25, plan.grid.frame.resolution);
  for (size_t k = 0; k < plan.stations.size(); ++k) {
    const PlannedStation& s = plan.stations[k];
    dxf.writePoint(*w, DL_PointData(s.x, s.y, 0.0), on_layer);
    dxf.writeText(*w,
                  DL_TextData(s.x + 0.2, s.y + 0.2, 0.0, 0.0, 0.0, 0.0, text_height, 1.0, 0, 0, 0,
                              absl::StrCat(k + 1), "Standard", 0.0),
                  on_layer);
  }
  w->sectionEnd();
  dxf.writeObjects(*w);
  dxf.writeObjectsEnd(*w);
  w->dxfEOF();
  w->close();
  return absl::OkStatus();
}

}  // namespace scanforge
