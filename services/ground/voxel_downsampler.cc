#include "services/ground/voxel_downsampler.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace scanforge {

VoxelDownsampler::VoxelDownsampler(const CandidateLayout& layout)
    : layout_(layout), columns_(std::in_place, layout) {}

void VoxelDownsampler::Add(double x, double y, double z) {
  const VoxelIndex k = layout_.IndexOf(x, y, z);
  const uint64_t key = CandidateLayout::Pack(k);
  const uint32_t low = static_cast<uint32_t>(key), high = static_cast<uint32_t>(key >> 32);
  uint32_t& head = columns_->head(k);
  uint32_t i = head;
  while (i != VoxelColumns::kEnd && (at(i).key_low != low || at(i).key_high != high)) {
    i = at(i).next;
  }
  if (i == VoxelColumns::kEnd) {
    if ((size_ >> kChunkBits) == chunks_.size()) {
      // Not value-initialised: each record is written whole when its voxel is first hit, and
      // zeroing 2 MiB for a tile that gets a handful of voxels costs more than the tile.
      chunks_.emplace_back(new Voxel[size_t{1} << kChunkBits]);
    }
    i = size_++;
    at(i) = Voxel{0, 0, 0, 0, 0, head, low, high};
    head = i;
  }
  // Offsets from the voxel's corner are below a voxel's size, so float sums put a centroid of N
  // points within about N x 0.3 nm of the exact one at 5 mm voxels (0.3 um for a thousand).
  Voxel& v = at(i);
  const double voxel = layout_.voxel_size;
  v.dx += static_cast<float>(x - layout_.origin_x() - k.x * voxel);
  v.dy += static_cast<float>(y - layout_.origin_y() - k.y * voxel);
  const float dz = static_cast<float>(z - k.z * voxel);
  v.dz += dz;
  v.dzz += dz * dz;
  ++v.count;
  ++points_;
}

CandidateTile VoxelDownsampler::Build() && {
  columns_.reset();
  CandidateTile tile;
  tile.layout = layout_;
  const int cells = layout_.cells();
  tile.cells_x = tile.cells_y = cells;
  const size_t n = size_;
  const double voxel = layout_.voxel_size;
  auto centroid = [&](uint32_t i, double& x, double& y, double& z) {
    Voxel& v = at(i);
    const VoxelIndex k = CandidateLayout::Unpack(uint64_t{v.key_high} << 32 | v.key_low);
    x = k.x * voxel + static_cast<double>(v.dx) / v.count;
    y = k.y * voxel + static_cast<double>(v.dy) / v.count;
    z = k.z * voxel + static_cast<double>(v.dz) / v.count;
  };
  // Each voxel's place in index-cell order (stable: first hit first within a cell).
  std::vector<uint32_t> place(n);
  std::vector<uint32_t> cell_count(static_cast<size_t>(cells) * cells + 1, 0);
  for (uint32_t i = 0; i < n; ++i) {
    double x, y, z;
    centroid(i, x, y, z);
    const int cx = std::clamp(static_cast<int>(x / layout_.cell_size), 0, cells - 1);
    const int cy = std::clamp(static_cast<int>(y / layout_.cell_size), 0, cells - 1);
    place[i] = static_cast<uint32_t>(cy * cells + cx);
    ++cell_count[place[i] + 1];
  }
  std::partial_sum(cell_count.begin(), cell_count.end(), cell_count.begin());
  tile.cell_start = cell_count;
  for (uint32_t i = 0; i < n; ++i) place[i] = cell_count[place[i]]++;
  // The records are put in that order where they are, so that the tile's columns can then be
  // appended while the chunks behind them are freed: the build never holds both in full.
  for (uint32_t i = 0; i < n; ++i) {
    while (place[i] != i) {
      const uint32_t j = place[i];
      std::swap(at(i), at(j));
      std::swap(place[i], place[j]);
    }
  }
  std::vector<uint32_t>().swap(place);
  tile.x.reserve(n);
  tile.y.reserve(n);
  tile.z.reserve(n);
  tile.count.reserve(n);
  tile.z_variance.reserve(n);
  tile.voxel.reserve(n);
  for (uint32_t i = 0; i < n; ++i) {
    double x, y, z;
    centroid(i, x, y, z);
    const Voxel& v = at(i);
    tile.x.push_back(static_cast<float>(x));
    tile.y.push_back(static_cast<float>(y));
    tile.z.push_back(static_cast<float>(z));
    tile.count.push_back(v.count);
    const double mean_dz = static_cast<double>(v.dz) / v.count;
    tile.z_variance.push_back(static_cast<float>(
        std::max(0.0, static_cast<double>(v.dzz) / v.count - mean_dz * mean_dz)));
    tile.voxel.push_back(uint64_t{v.key_high} << 32 | v.key_low);
    if (((i + 1) & ((1u << kChunkBits) - 1)) == 0) chunks_[i >> kChunkBits].reset();
  }
  chunks_.clear();
  return tile;
}

}  // namespace scanforge
