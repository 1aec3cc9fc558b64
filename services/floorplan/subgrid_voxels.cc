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
  marked_bricks_.assign((voxels / 512 + 63) / 64, 0);
  // The bricks' voxels beyond the sub-grid count as traversed, so that its edge bricks can be
  // all marked; no ray reaches them (Trace stops at the sub-grid's faces) and nothing reads them.
  const int padded_cols = static_cast<int>(brick_cols_) << kBrickShift;
  const int padded_rows = static_cast<int>(brick_rows) << kBrickShift;
  const int padded_levels = static_cast<int>(brick_levels_) << kBrickShift;
  for (int lj = 0; lj < padded_rows; ++lj) {
    for (int li = 0; li < padded_cols; ++li) {
      const bool outside = lj >= rows || li >= cols;
      for (int k = outside ? 0 : levels_; k < padded_levels; ++k) {
        const uint32_t local = Local(li, lj, k);
        bits_[Word(kTraversed, local)] |= Bit(local);
      }
    }
  }
}

}  // namespace scanforge
