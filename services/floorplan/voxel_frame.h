#ifndef SCANFORGE_SERVICES_FLOORPLAN_VOXEL_FRAME_H_
#define SCANFORGE_SERVICES_FLOORPLAN_VOXEL_FRAME_H_

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "Eigen/Core"
#include "common/raster/height_grid.h"

namespace scanforge {

// The tri-state voxel grid's lattice (thesis §4.2.1): W × L × H voxels of side r_v from the
// workspace's minimum corner; voxel (i, j, k) holds [min + (i, j, k) r_v, min + (i+1, j+1, k+1)
// r_v).
struct VoxelFrame {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  double size = 0.05;
  int nx = 0, ny = 0, nz = 0;

  int IndexX(double x) const { return static_cast<int>(std::floor((x - min.x()) / size)); }
  int IndexY(double y) const { return static_cast<int>(std::floor((y - min.y()) / size)); }
  int IndexZ(double z) const { return static_cast<int>(std::floor((z - min.z()) / size)); }
  double CenterZ(int k) const { return min.z() + (k + 0.5) * size; }
  bool Contains(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz;
  }
  // One key per voxel of the whole grid.
  uint64_t Key(int i, int j, int k) const {
    return (static_cast<uint64_t>(k) * ny + static_cast<uint64_t>(j)) * nx +
           static_cast<uint64_t>(i);
  }
  // The plan images' frame: one pixel per voxel column.
  GridFrame Columns() const {
    return {
        .origin_x = min.x(), .origin_y = min.y(), .resolution = size, .width = nx, .height = ny};
  }
};

// The voxel grid cut into sub-grids of side × side columns (every level), the unit the ray
// tracing holds in memory.
struct SubgridLayout {
  VoxelFrame frame;
  int side = 512;

  int count_x() const { return (frame.nx + side - 1) / side; }
  int count_y() const { return (frame.ny + side - 1) / side; }
  int count() const { return count_x() * count_y(); }
  int Of(int sx, int sy) const { return sy * count_x() + sx; }
  // Its first column and row and its extent (smaller at the east and north edges).
  int col0(int index) const { return (index % count_x()) * side; }
  int row0(int index) const { return (index / count_x()) * side; }
  int cols(int index) const { return std::min(side, frame.nx - col0(index)); }
  int rows(int index) const { return std::min(side, frame.ny - row0(index)); }
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_VOXEL_FRAME_H_
