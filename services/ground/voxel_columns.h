#ifndef SCANFORGE_SERVICES_GROUND_VOXEL_COLUMNS_H_
#define SCANFORGE_SERVICES_GROUND_VOXEL_COLUMNS_H_

#include <cstdint>
#include <vector>

#include "services/ground/candidate_tile.h"

namespace scanforge {

// A fixed grid over a tile's voxel columns, each cell the head of a chain of the voxels in its
// columns (the chain's links are the user's). It finds a voxel in a step or two where a hash map
// over the voxels would cost 20-40 bytes each and double as it grows: at the default 5 mm voxel
// and 10 m tile a head is one column (16 MiB of heads); finer voxels or larger tiles share a head
// among span × span columns, so that there are never more than 2048 × 2048 heads.
class VoxelColumns {
 public:
  static constexpr uint32_t kEnd = ~uint32_t{0};

  explicit VoxelColumns(const CandidateLayout& layout);

  // The chain head of voxel k's column (k from CandidateLayout::IndexOf or Unpack).
  uint32_t& head(const VoxelIndex& k) { return heads_[Slot(k)]; }
  uint32_t head(const VoxelIndex& k) const { return heads_[Slot(k)]; }

 private:
  size_t Slot(const VoxelIndex& k) const {
    return static_cast<size_t>(k.y / span_) * side_ + static_cast<size_t>(k.x / span_);
  }

  int span_;  // voxel columns per head and axis
  int side_;  // heads per axis
  std::vector<uint32_t> heads_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_VOXEL_COLUMNS_H_
