#ifndef SCANFORGE_SERVICES_FLOORPLAN_COLUMN_RASTERS_H_
#define SCANFORGE_SERVICES_FLOORPLAN_COLUMN_RASTERS_H_

#include <cstdint>
#include <vector>

#include "common/raster/height_grid.h"
#include "services/floorplan/subgrid_voxels.h"
#include "services/floorplan/voxel_frame.h"

namespace scanforge {

// What phases 2 and 3 read of the voxel grid, one value per voxel column (W × L, row-major, row 0
// south): Ĥ (full or unknown voxels in the whole column, §4.2.2) and, per height limit Δ_h, H̃
// (empty voxels with f_g + r_v <= v_z <= f_g + Δ_h, 4.1) and M (a full voxel there).
struct ColumnRasters {
  ColumnRasters(const VoxelFrame& frame, const std::vector<double>& height_limits);

  // Adds the columns of `voxels`, whose floor heights are `floor` (on frame.Columns()).
  void Add(const SubgridVoxels& voxels, const HeightGrid& floor);

  VoxelFrame frame;
  std::vector<double> height_limits;
  std::vector<uint16_t> structural_count;              // Ĥ
  std::vector<std::vector<uint16_t>> empty_count;      // H̃ per limit
  std::vector<std::vector<uint8_t>> full_below_limit;  // M per limit
  uint64_t voxels_full = 0, voxels_empty = 0, voxels_unknown = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_COLUMN_RASTERS_H_
