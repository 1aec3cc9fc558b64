#ifndef SCANFORGE_TOOLS_SIMULATE_FLOOR_GRID_H_
#define SCANFORGE_TOOLS_SIMULATE_FLOOR_GRID_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "tools/simulate/warehouse.h"

namespace scanforge::simulate {

// The true floor height grid a ground segmentation's filled height grid (thesis §3.3.5) is
// compared with. Cell (row, column) covers [origin + (column, row) * resolution, + resolution)
// and holds FloorHeight at its centre, NaN where IsFloorAt is false there. Row 0 is the
// southernmost (lowest y), columns run east (+x).
struct FloorGridLayout {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double resolution = 0.01;
  int64_t rows = 0;
  int64_t columns = 0;

  Eigen::Vector2d CellCentre(int64_t row, int64_t column) const {
    return origin + resolution * Eigen::Vector2d(static_cast<double>(column) + 0.5,
                                                 static_cast<double>(row) + 0.5);
  }
};

// The grid covering the hall, its origin on a multiple of the resolution.
FloorGridLayout LayoutFloorGrid(const Warehouse& warehouse, double resolution);

// `raster_path`: rows * columns float32, little-endian, row-major, no header (a 60 m x 40 m hall
// at 1 cm is 96 MB, written a row at a time). `sidecar_path`: the layout and encoding as JSON.
absl::Status WriteFloorGrid(const Warehouse& warehouse, double resolution,
                            const std::string& raster_path, const std::string& sidecar_path);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_FLOOR_GRID_H_
