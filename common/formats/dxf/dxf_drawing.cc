#include "common/formats/dxf/dxf_drawing.h"

#include <dxflib/dl_dxf.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

bool EndsWithEof(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() < 8) return false;
  in.seekg(-8, std::ios::end);
  std::string tail(8, '\0');
  in.read(tail.data(), 8);
  return in && tail.find("EOF") != std::string::npos;
}

}  // namespace

void DxfDrawing::AddLayer(const std::string& name, int color) { layers_.push_back({name, color}); }

void DxfDrawing::AddPolyline(const std::string& layer, const std::vector<Eigen::Vector2d>& points,
                             bool closed) {
  polylines_.push_back({layer, points, closed});
}

void DxfDrawing::AddPoint(const std::string& layer, const Eigen::Vector2d& point) {
  points_.push_back({layer, point});
}

void DxfDrawing::AddText(const std::string& layer, const Eigen::Vector2d& at, double height,
                         const std::string& text) {
  texts_.push_back({layer, at, height, text});
}

absl::Status DxfDrawing::Write(const std::string& path) const {
  const std::string partial = path + ".partial";
  DL_Dxf dxf;
  std::unique_ptr<DL_WriterA> dw(dxf.out(partial.c_str(), DL_Codes::AC1015));
  if (dw == nullptr || dw->openFailed()) {
    return absl::UnavailableError(absl::StrCat(partial, ": cannot create"));
  }
  dxf.writeHeader(*dw);
  dw->dxfString(9, "$INSUNITS");
  dw->dxfInt(70, 6);  // metres
  dw->dxfString(9, "$MEASUREMENT");
  dw->dxfInt(70, 1);  // metric
  dw->sectionEnd();

  dw->sectionTables();
  dxf.writeVPort(*dw);
  dw->tableLinetypes(3);
  dxf.writeLinetype(*dw, DL_LinetypeData("BYBLOCK", "", 0, 0, 0.0));
  dxf.writeLinetype(*dw, DL_LinetypeData("BYLAYER", "", 0, 0, 0.0));
  dxf.writeLinetype(*dw, DL_LinetypeData("CONTINUOUS", "Solid line", 0, 0, 0.0));
  dw->tableEnd();
  dw->tableLayers(static_cast<int>(layers_.size()) + 1);
  dxf.writeLayer(*dw, DL_LayerData("0", 0), DL_Attributes("", 7, 0, "CONTINUOUS", 1.0));
  for (const Layer& layer : layers_) {
    dxf.writeLayer(*dw, DL_LayerData(layer.name, 0),
                   DL_Attributes("", layer.color, 0, "CONTINUOUS", 1.0));
  }
  dw->tableEnd();
  dw->tableStyle(1);
  dxf.writeStyle(*dw, DL_StyleData("Standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw->tableEnd();
  dxf.writeView(*dw);
  dxf.writeUcs(*dw);
  dw->tableAppid(1);
  dxf.writeAppid(*dw, "ACAD");
  dw->tableEnd();
  dxf.writeDimStyle(*dw, 1, 1, 1, 1, 1);
  dxf.writeBlockRecord(*dw);
  dw->tableEnd();
  dw->sectionEnd();

  dw->sectionBlocks();
  for (const char* block : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
    dxf.writeBlock(*dw, DL_BlockData(block, 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(*dw, block);
  }
  dw->sectionEnd();

  dw->sectionEntities();
  for (const Polyline& line : polylines_) {
    const DL_Attributes attributes(line.layer, 256, -1, "BYLAYER", 1.0);  // colour BYLAYER
    dxf.writePolyline(
        *dw, DL_PolylineData(static_cast<int>(line.points.size()), 0, 0, line.closed ? 1 : 0),
        attributes);
    for (const Eigen::Vector2d& p : line.points) {
      dxf.writeVertex(*dw, DL_VertexData(p.x(), p.y(), 0.0, 0.0));
    }
    dxf.writePolylineEnd(*dw);
  }
  for (const Point& point : points_) {
    dxf.writePoint(*dw, DL_PointData(point.at.x(), point.at.y(), 0.0),
                   DL_Attributes(point.layer, 256, -1, "BYLAYER", 1.0));
  }
  for (const Text& text : texts_) {
    dxf.writeText(*dw,
                  DL_TextData(text.at.x(), text.at.y(), 0.0, 0.0, 0.0, 0.0, text.height, 1.0, 0, 0,
                              0, text.text, "Standard", 0.0),
                  DL_Attributes(text.layer, 256, -1, "BYLAYER", 1.0));
  }
  dw->sectionEnd();
  dxf.writeObjects(*dw);
  dxf.writeObjectsEnd(*dw);
  dw->dxfEOF();
  dw->close();
  // dxflib does not report failed writes; a file that does not end in its EOF marker is one.
  std::error_code error;
  if (!EndsWithEof(partial)) {
    std::filesystem::remove(partial, error);
    return absl::UnavailableError(absl::StrCat(partial, ": write failed (disk full?)"));
  }
  std::filesystem::rename(partial, path, error);
  if (error) return absl::UnavailableError(absl::StrCat(path, ": ", error.message()));
  return absl::OkStatus();
}

}  // namespace scanforge
