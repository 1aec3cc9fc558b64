#include "services/floorplan/subgrid_voxels.h"

namespace scanforge {

SubgridVoxels::SubgridVoxels(const VoxelFrame& frame, int col0, int row0, int cols, int rows)
    : size_(frame.size), col0_(col0), row0_(row0), cols_(cols), rows_(rows), levels_(frame.nz) {
  const size_t voxels = static_cast<size_t>(cols) * rows * static_cast<size_t>(levels_);
  full_.assign((voxels + 63) / 64, 0);
  traversed_.assign((voxels + 63) / 64, 0);
}

}  // namespace scanforge
