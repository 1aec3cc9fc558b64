#ifndef SCANFORGE_SERVICES_GROUND_VOXEL_COLUMNS_H_
#define SCANFORGE_SERVICES_GROUND_VOXEL_COLUMNS_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "services/ground/candidate_tile.h"

namespace scanforge {

// A fixed grid over a tile's voxel columns, each cell the head of a chain of the voxels in its
// columns (the chain's links are the user's). It finds a voxel in a step or two where a hash map
// over the voxels would cost 20-40 bytes each and double as it grows: at the default 5 mm voxel
// and 10 m tile a head is one column (16 MiB of heads); finer voxels or larger tiles share a head
// among span × span columns, so that there are never more than 2048 × 2048 heads.
//
// The heads come in blocks of kBlockSide² allocated when a voxel first lands in them: a tile
// holds floor where the scans reach it, and a sparse survey's tiles at the hall's edge hold only
// the few points that pass a door or an outlier, so a tile costs memory (and the time to fill
// it) for the area it covers, not for its size (a 50 x 30 m survey at 15 mrad with 1e-4
// outliers: 189 tiles, of which the hall covers at most 24).
class VoxelColumns {
 public:
  static constexpr uint32_t kEnd = ~uint32_t{0};

  explicit VoxelColumns(const CandidateLayout& layout);

  // The chain head of voxel k's column (k from CandidateLayout::IndexOf or Unpack).
  uint32_t& head(const VoxelIndex& k);
  uint32_t head(const VoxelIndex& k) const {
    const Slot s = SlotOf(k);
    const uint32_t* block = blocks_[s.block].get();
    return block == nullptr ? kEnd : block[s.within];
  }

 private:
  static constexpr int kBlockBits = 5;  // 32 x 32 heads: 4 KiB
  static constexpr int kBlockSide = 1 << kBlockBits;
  struct Slot {
    size_t block, within;
  };
  Slot SlotOf(const VoxelIndex& k) const {
    const uint32_t hx = static_cast<uint32_t>(k.x / span_), hy = static_cast<uint32_t>(k.y / span_);
    return {(hy >> kBlockBits) * blocks_per_side_ + (hx >> kBlockBits),
            ((hy & (kBlockSide - 1)) << kBlockBits) | (hx & (kBlockSide - 1))};
  }

  int span_;             // voxel columns per head and axis
  int blocks_per_side_;  // head blocks per axis
  std::vector<std::unique_ptr<uint32_t[]>> blocks_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_VOXEL_COLUMNS_H_
