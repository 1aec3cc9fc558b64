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
  constexpr int kBricks = 1 << (kSuperShift - kBrickShift);
  super_cols_ = (brick_cols_ + kBricks - 1) / kBricks;
  super_levels_ = (brick_levels_ + kBricks - 1) / kBricks;
  const size_t supers =
      static_cast<size_t>(super_cols_) * ((brick_rows + kBricks - 1) / kBricks) * super_levels_;
  marked_supers_.assign((supers + 63) / 64, 0);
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

void SubgridVoxels::MarkSuper(uint32_t brick) {
  constexpr uint32_t kBricks = 1 << (kSuperShift - kBrickShift);
  const uint32_t bk = brick % brick_levels_, column = brick / brick_levels_;
  const uint32_t bi = column % brick_cols_, bj = column / brick_cols_;
  const uint32_t brick_rows =
      static_cast<uint32_t>(bits_.size() / 2 / kBrickWords) / (brick_cols_ * brick_levels_);
  const uint32_t i0 = bi & ~(kBricks - 1), j0 = bj & ~(kBricks - 1), k0 = bk & ~(kBricks - 1);
  // Bricks beyond the sub-grid's count as marked: no ray reaches them.
  for (uint32_t j = j0; j < std::min(j0 + kBricks, brick_rows); ++j) {
    for (uint32_t i = i0; i < std::min(i0 + kBricks, brick_cols_); ++i) {
      for (uint32_t k = k0; k < std::min(k0 + kBricks, brick_levels_); ++k) {
        if (!BrickMarked(((j * brick_cols_ + i) * brick_levels_ + k) << kBrickVoxelShift)) return;
      }
    }
  }
  const uint32_t super =
      SuperIndex(static_cast<int>(bi << kBrickShift), static_cast<int>(bj << kBrickShift),
                 static_cast<int>(bk << kBrickShift));
  std::atomic_ref<uint64_t>(marked_supers_[super >> 6])
      .fetch_or(uint64_t{1} << (super & 63), std::memory_order_relaxed);
}

}  // namespace scanforge
