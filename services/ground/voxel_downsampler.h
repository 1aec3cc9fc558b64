#ifndef SCANFORGE_SERVICES_GROUND_VOXEL_DOWNSAMPLER_H_
#define SCANFORGE_SERVICES_GROUND_VOXEL_DOWNSAMPLER_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "services/ground/candidate_tile.h"
#include "services/ground/voxel_columns.h"

namespace scanforge {

// Phase 3's down-sampling (thesis §3.3.2): merges one tile's points inside V into the centroids
// of their voxels; Build() sorts the centroids into index cells.
//
// What it holds is phase 3's working set, and it grows with the voxels, never with the points:
// a tile in a large hall is seen by many stations, so its points grow with the survey while its
// voxels are bounded by its floor area. A voxel is a 32-byte record in chunks that never move,
// found through VoxelColumns: no hash map, and nothing that doubles and copies.
class VoxelDownsampler {
 public:
  explicit VoxelDownsampler(const CandidateLayout& layout);
  VoxelDownsampler(VoxelDownsampler&&) = default;
  VoxelDownsampler& operator=(VoxelDownsampler&&) = default;

  void Add(double x, double y, double z);
  uint64_t points() const { return points_; }
  size_t voxels() const { return size_; }
  // The centroids in index-cell order; within a cell in the order their voxels were first hit.
  CandidateTile Build() &&;

 private:
  static constexpr int kChunkBits = 16;
  struct Voxel {
    float dx, dy, dz;  // sums of the points' offsets from the voxel's corner
    float dzz;         // and of the squares of the z offsets
    uint32_t count;
    uint32_t next;               // the next voxel under the same column head, or VoxelColumns::kEnd
    uint32_t key_low, key_high;  // CandidateLayout::Pack, in two words to keep 4-byte alignment
  };

  Voxel& at(uint32_t i) { return chunks_[i >> kChunkBits][i & ((1u << kChunkBits) - 1)]; }

  CandidateLayout layout_;
  std::optional<VoxelColumns> columns_;  // released by Build
  std::vector<std::unique_ptr<Voxel[]>> chunks_;
  uint32_t size_ = 0;
  uint64_t points_ = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_VOXEL_DOWNSAMPLER_H_
