#include "tools/simulate/scan_grid.h"

#include <cmath>

namespace scanforge::simulate {
namespace {

constexpr double kDegrees = M_PI / 180;

}  // namespace

ScanGrid::ScanGrid(const ScannerOptions& options)
    : step_(options.step_mrad * 1e-3), max_elevation_(options.max_elevation_deg * kDegrees) {
  columns_ = std::max<int64_t>(1, std::llround(2 * M_PI / step_));
  azimuth_step_ = 2 * M_PI / static_cast<double>(columns_);
  // The epsilon keeps the minimum elevation itself when the range is a whole number of steps.
  const auto rows =
      static_cast<int64_t>(std::floor(
          (options.max_elevation_deg - options.min_elevation_deg) * kDegrees / step_ + 1e-9)) +
      1;
  for (int64_t r = 0; r < rows; ++r) {
    sin_elevation_.push_back(std::sin(Elevation(r)));
    cos_elevation_.push_back(std::cos(Elevation(r)));
  }
}

Eigen::Vector3d ScanGrid::Direction(int64_t row, int64_t column, double yaw) const {
  const double azimuth = Azimuth(column) + yaw;
  return {cos_elevation_[row] * std::cos(azimuth), cos_elevation_[row] * std::sin(azimuth),
          sin_elevation_[row]};
}

}  // namespace scanforge::simulate
