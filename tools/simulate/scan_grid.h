#ifndef SCANFORGE_TOOLS_SIMULATE_SCAN_GRID_H_
#define SCANFORGE_TOOLS_SIMULATE_SCAN_GRID_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "tools/simulate/scanner_options.h"

namespace scanforge::simulate {

// The beam directions of one scan, as the row/column grid a structured scan (E57, PTX) stores.
// Column c is azimuth 2 pi c / columns, counter-clockwise from the scan frame's +x: the step is
// rounded so the circle closes exactly. Row r is elevation max - r * step, top row first, down
// to the last row at or above the minimum elevation.
class ScanGrid {
 public:
  explicit ScanGrid(const ScannerOptions& options);

  int64_t rows() const { return static_cast<int64_t>(sin_elevation_.size()); }
  int64_t columns() const { return columns_; }
  int64_t rays() const { return rows() * columns(); }
  double Elevation(int64_t row) const { return max_elevation_ - static_cast<double>(row) * step_; }
  double Azimuth(int64_t column) const { return azimuth_step_ * static_cast<double>(column); }
  double sin_elevation(int64_t row) const { return sin_elevation_[row]; }
  double cos_elevation(int64_t row) const { return cos_elevation_[row]; }
  // Unit direction in the scan frame, azimuth offset by `yaw` (the scan's turn in the world).
  Eigen::Vector3d Direction(int64_t row, int64_t column, double yaw = 0) const;

 private:
  double step_;
  double max_elevation_;
  double azimuth_step_;
  int64_t columns_;
  std::vector<double> sin_elevation_, cos_elevation_;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SCAN_GRID_H_
