#include "tools/simulate/floor_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/util/atomic_file.h"
#include "tools/simulate/binary_file.h"
#include "tools/simulate/json_writer.h"

namespace scanforge::simulate {

FloorGridLayout LayoutFloorGrid(const Warehouse& warehouse, double resolution) {
  const Eigen::AlignedBox2d box = Bounds(warehouse.hall);
  FloorGridLayout layout;
  layout.resolution = resolution;
  layout.origin = (box.min() / resolution).array().floor() * resolution;
  const Eigen::Vector2d size = box.max() - layout.origin;
  layout.columns = static_cast<int64_t>(std::ceil(size.x() / resolution));
  layout.rows = static_cast<int64_t>(std::ceil(size.y() / resolution));
  return layout;
}

absl::Status WriteFloorGrid(const Warehouse& warehouse, double resolution,
                            const std::string& raster_path, const std::string& sidecar_path) {
  if (!(resolution > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("floor grid resolution ", resolution, " must be > 0"));
  }
  const FloorGridLayout layout = LayoutFloorGrid(warehouse, resolution);
  absl::StatusOr<std::unique_ptr<BinaryFile>> file = BinaryFile::Create(raster_path);
  if (!file.ok()) return file.status();

  // The floor is HeightX + HeightY + bumps + pit (floor_model.h): the x part is computed once
  // per column, the y part once per row, the bumps only near each bump, the pit only in it.
  const double x0 = layout.CellCentre(0, 0).x();
  std::vector<double> height_x(layout.columns);
  for (int64_t j = 0; j < layout.columns; ++j) {
    height_x[j] = warehouse.floor.HeightX(layout.CellCentre(0, j).x());
  }
  std::vector<const Footprint*> solids;
  for (const Footprint& f : warehouse.footprints) {
    if (f.solid) solids.push_back(&f);
  }
  std::vector<double> row(layout.columns);
  std::vector<float> out(layout.columns);
  float z_min = std::numeric_limits<float>::infinity();
  float z_max = -z_min;
  for (int64_t i = 0; i < layout.rows; ++i) {
    const double y = layout.CellCentre(i, 0).y();
    const double height_y = warehouse.floor.HeightY(y);
    for (int64_t j = 0; j < layout.columns; ++j) row[j] = height_x[j] + height_y;
    warehouse.floor.AddBumpsAlongRow(y, x0, resolution, absl::MakeSpan(row));
    warehouse.floor.AddPitAlongRow(y, x0, resolution, absl::MakeSpan(row));
    for (int64_t j = 0; j < layout.columns; ++j) {
      const bool inside = ConvexContains(warehouse.hall, layout.CellCentre(i, j));
      out[j] = inside ? static_cast<float>(row[j]) : std::numeric_limits<float>::quiet_NaN();
    }
    for (const Footprint* f : solids) {
      const Eigen::AlignedBox2d box = Bounds(f->polygon);
      if (y < box.min().y() || y > box.max().y()) continue;
      const int64_t first =
          std::max<int64_t>(0, static_cast<int64_t>((box.min().x() - x0) / resolution));
      const int64_t last = std::min<int64_t>(
          layout.columns - 1, static_cast<int64_t>((box.max().x() - x0) / resolution) + 1);
      for (int64_t j = first; j <= last; ++j) {
        if (ConvexContains(f->polygon, layout.CellCentre(i, j))) {
          out[j] = std::numeric_limits<float>::quiet_NaN();
        }
      }
    }
    for (const float z : out) {
      if (!std::isnan(z)) {
        z_min = std::min(z_min, z);
        z_max = std::max(z_max, z);
      }
    }
    if (absl::Status s = (*file)->Write(out.data(), out.size() * sizeof(float)); !s.ok()) {
      return s;
    }
  }
  if (absl::Status s = (*file)->Close(); !s.ok()) return s;

  JsonWriter json;
  json.BeginObject()
      .Key("encoding")
      .String("float32 little-endian, row-major, no header; NaN where there is no floor")
      .Key("rows")
      .Int(layout.rows)
      .Key("columns")
      .Int(layout.columns)
      .Key("resolution")
      .Number(resolution)
      .Key("origin")
      .Point(layout.origin)
      .Key("cell_centre")
      .String("origin + (column + 0.5, row + 0.5) * resolution; row 0 is the lowest y")
      .Key("z_min")
      .Number(z_min)
      .Key("z_max")
      .Number(z_max)
      .EndObject();
  return WriteFileAtomically(sidecar_path, json.Finish(), 0644);
}

}  // namespace scanforge::simulate
