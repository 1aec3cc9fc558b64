#include "services/ground/voxel_columns.h"

#include <algorithm>

namespace scanforge {
namespace {

constexpr int kMaxHeadSide = 2048;

}  // namespace

VoxelColumns::VoxelColumns(const CandidateLayout& layout)
    : span_((layout.voxels_per_side() + kMaxHeadSide - 1) / kMaxHeadSide) {
  const int side = (layout.voxels_per_side() + span_ - 1) / span_;
  blocks_per_side_ = (side + kBlockSide - 1) / kBlockSide;
  blocks_.resize(static_cast<size_t>(blocks_per_side_) * blocks_per_side_);
}

uint32_t& VoxelColumns::head(const VoxelIndex& k) {
  const Slot s = SlotOf(k);
  std::unique_ptr<uint32_t[]>& block = blocks_[s.block];
  if (block == nullptr) {
    block.reset(new uint32_t[kBlockSide * kBlockSide]);
    std::fill_n(block.get(), kBlockSide * kBlockSide, kEnd);
  }
  return block[s.within];
}

}  // namespace scanforge
