#include "services/floorplan/subgrid_voxels.h"

namespace scanforge {

SubgridVoxels::SubgridVoxels(const VoxelFrame& frame, int col0, int row0, int cols, int rows)
    : size_(frame.size),
      col0_(col0),
      row0_(row0),
      cols_(cols),
      rows_(rows),
      levels_(frame.nz),
      brick_cols_(static_cast<uint32_t>((cols + kBrickMask) >> kBrickShift)),
      brick_levels_(static_cast<uint32_t>((levels_ + kBrickMask) >> kBrickShift)) {
  const size_t brick_rows = static_cast<size_t>((rows + kBrickMask) >> kBrickShift);
  const size_t voxels = brick_rows * brick_cols_ * brick_levels_ << (3 * kBrickShift);
  bits_.assign(voxels / 64 * 2, 0);
}

}  // namespace scanforge
