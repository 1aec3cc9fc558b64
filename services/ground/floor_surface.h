#ifndef SCANFORGE_SERVICES_GROUND_FLOOR_SURFACE_H_
#define SCANFORGE_SERVICES_GROUND_FLOOR_SURFACE_H_

#include <optional>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/raster/grid_source.h"
#include "common/raster/height_grid.h"

namespace scanforge {

// The floor f_g(x, y) of a survey as the later chapters use it (thesis §4.2.1: which points and
// voxels lie on or above the ground; §5.2.3: the pose of a vehicle on it): the ground job's
// filled height grid, held in memory at a resolution the caller picks, read bilinearly.
class FloorSurface {
 public:
  FloorSurface() = default;
  explicit FloorSurface(HeightGrid grid) : grid_(std::move(grid)) {}

  // `source` at `resolution` metres a cell (never finer than the source's own): each cell the
  // mean of the source cells it covers that hold a height. The source is read a band at a time.
  static absl::StatusOr<FloorSurface> Resample(const GridSource& source, double resolution);

  const HeightGrid& grid() const { return grid_; }
  const GridFrame& frame() const { return grid_.frame(); }

  // The floor's height at (x, y), bilinear between the four nearest cell centres; where some of
  // them have no height, the mean of those that do. None when all four are empty.
  std::optional<double> HeightAt(double x, double y) const;
  // The floor's upward unit normal at (x, y) from the heights `baseline` metres either side
  // (at least one cell); none where those heights are missing.
  std::optional<Eigen::Vector3d> NormalAt(double x, double y, double baseline) const;

 private:
  HeightGrid grid_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_FLOOR_SURFACE_H_
