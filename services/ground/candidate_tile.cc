#include "services/ground/candidate_tile.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

constexpr int kAxisBits = 21;
constexpr int64_t kAxisMask = (int64_t{1} << kAxisBits) - 1;
constexpr int64_t kZBias = int64_t{1} << 21;  // z voxels are signed
constexpr uint32_t kMagic = 0x43545346;       // "FSTC"

template <typename T>
void Append(std::string& out, const std::vector<T>& column) {
  out.append(reinterpret_cast<const char*>(column.data()), column.size() * sizeof(T));
}

template <typename T>
bool Take(absl::string_view& in, size_t n, std::vector<T>& column) {
  if (in.size() < n * sizeof(T)) return false;
  column.resize(n);
  std::memcpy(column.data(), in.data(), n * sizeof(T));
  in.remove_prefix(n * sizeof(T));
  return true;
}

}  // namespace

int CandidateLayout::cells() const {
  return std::max(1, static_cast<int>(std::ceil(tile_size / cell_size)));
}

uint64_t CandidateLayout::VoxelOf(double x, double y, double z) const {
  const int64_t ix = static_cast<int64_t>(std::floor((x - origin_x()) / voxel_size)) & kAxisMask;
  const int64_t iy = static_cast<int64_t>(std::floor((y - origin_y()) / voxel_size)) & kAxisMask;
  const int64_t iz = (static_cast<int64_t>(std::floor(z / voxel_size)) + kZBias) &
                     ((int64_t{1} << (64 - 2 * kAxisBits)) - 1);
  return static_cast<uint64_t>(ix) | static_cast<uint64_t>(iy) << kAxisBits |
         static_cast<uint64_t>(iz) << (2 * kAxisBits);
}

VoxelIndex CandidateLayout::Unpack(uint64_t voxel) {
  return VoxelIndex{static_cast<int64_t>(voxel & kAxisMask),
                    static_cast<int64_t>((voxel >> kAxisBits) & kAxisMask),
                    static_cast<int64_t>(voxel >> (2 * kAxisBits))};
}

uint64_t CandidateLayout::Column(int64_t x, int64_t y) {
  return static_cast<uint64_t>(x + 1) << 32 | static_cast<uint64_t>(y + 1);
}

size_t CandidateTile::bytes() const {
  return sizeof(*this) + size() * (3 * sizeof(float) + sizeof(uint32_t) + sizeof(uint64_t)) +
         (cell_start.size() + source.size()) * sizeof(uint32_t);
}

CandidateTile CandidateTile::Halo(int dx, int dy, int depth) const {
  CandidateTile halo;
  halo.layout = layout;
  const int cells = layout.cells();
  depth = std::clamp(depth, 1, cells);
  auto span = [&](int d, int& first, int& count) {
    first = d > 0 ? cells - depth : 0;
    count = d == 0 ? cells : depth;
  };
  span(dx, halo.cell_x0, halo.cells_x);
  span(dy, halo.cell_y0, halo.cells_y);
  halo.cell_start.reserve(static_cast<size_t>(halo.cells_x) * halo.cells_y + 1);
  halo.cell_start.push_back(0);
  for (int cy = halo.cell_y0; cy < halo.cell_y0 + halo.cells_y; ++cy) {
    for (int cx = halo.cell_x0; cx < halo.cell_x0 + halo.cells_x; ++cx) {
      const size_t c = static_cast<size_t>(cy - cell_y0) * cells_x + (cx - cell_x0);
      for (uint32_t i = cell_start[c]; i < cell_start[c + 1]; ++i) {
        halo.x.push_back(x[i]);
        halo.y.push_back(y[i]);
        halo.z.push_back(z[i]);
        halo.count.push_back(count[i]);
        halo.voxel.push_back(voxel[i]);
        halo.source.push_back(Source(i));
      }
      halo.cell_start.push_back(static_cast<uint32_t>(halo.z.size()));
    }
  }
  return halo;
}

std::string CandidateTile::Serialize() const {
  std::string out;
  out.reserve(bytes() + 64);
  const uint32_t header[4] = {kMagic, static_cast<uint32_t>(size()),
                              static_cast<uint32_t>(cell_start.size()),
                              static_cast<uint32_t>(source.size())};
  out.append(reinterpret_cast<const char*>(header), sizeof(header));
  const int32_t cells[4] = {cell_x0, cell_y0, cells_x, cells_y};
  out.append(reinterpret_cast<const char*>(cells), sizeof(cells));
  const int32_t tile[2] = {layout.tile.tx, layout.tile.ty};
  out.append(reinterpret_cast<const char*>(tile), sizeof(tile));
  const double sizes[3] = {layout.tile_size, layout.voxel_size, layout.cell_size};
  out.append(reinterpret_cast<const char*>(sizes), sizeof(sizes));
  Append(out, x);
  Append(out, y);
  Append(out, z);
  Append(out, count);
  Append(out, voxel);
  Append(out, cell_start);
  Append(out, source);
  return out;
}

absl::StatusOr<CandidateTile> CandidateTile::Parse(absl::string_view in) {
  uint32_t header[4];
  int32_t cells[4];
  int32_t tile[2];
  double sizes[3];
  if (in.size() < sizeof(header) + sizeof(cells) + sizeof(tile) + sizeof(sizes)) {
    return absl::DataLossError("candidate tile: truncated header");
  }
  std::memcpy(header, in.data(), sizeof(header));
  std::memcpy(cells, in.data() + sizeof(header), sizeof(cells));
  std::memcpy(tile, in.data() + sizeof(header) + sizeof(cells), sizeof(tile));
  std::memcpy(sizes, in.data() + sizeof(header) + sizeof(cells) + sizeof(tile), sizeof(sizes));
  in.remove_prefix(sizeof(header) + sizeof(cells) + sizeof(tile) + sizeof(sizes));
  if (header[0] != kMagic) return absl::DataLossError("candidate tile: bad magic");
  CandidateTile out;
  out.layout = {TileCoord{tile[0], tile[1]}, sizes[0], sizes[1], sizes[2]};
  out.cell_x0 = cells[0];
  out.cell_y0 = cells[1];
  out.cells_x = cells[2];
  out.cells_y = cells[3];
  const size_t n = header[1];
  if (!Take(in, n, out.x) || !Take(in, n, out.y) || !Take(in, n, out.z) ||
      !Take(in, n, out.count) || !Take(in, n, out.voxel) || !Take(in, header[2], out.cell_start) ||
      !Take(in, header[3], out.source) || !in.empty()) {
    return absl::DataLossError(absl::StrCat("candidate tile ", tile[0], ",", tile[1],
                                            ": size does not match its ", n, " points"));
  }
  return out;
}

void VoxelDownsampler::Add(double x, double y, double z) {
  const uint64_t key = layout_.VoxelOf(x, y, z);
  auto [it, inserted] = index_.try_emplace(key, static_cast<uint32_t>(sums_.size()));
  if (inserted) {
    keys_.push_back(key);
    sums_.emplace_back();
  }
  Sum& sum = sums_[it->second];
  // Relative to the tile's origin so the sums keep their precision far from the world origin.
  sum.x += x - layout_.origin_x();
  sum.y += y - layout_.origin_y();
  sum.z += z;
  ++sum.count;
  ++points_;
}

CandidateTile VoxelDownsampler::Build() && {
  // The voxel map is the largest part of a tile's working set and is not needed from here on:
  // released before the tile is built, it does not add to phase 3's peak.
  absl::flat_hash_map<uint64_t, uint32_t>().swap(index_);
  CandidateTile tile;
  tile.layout = layout_;
  const int cells = layout_.cells();
  tile.cells_x = tile.cells_y = cells;
  const size_t n = sums_.size();
  std::vector<uint32_t> cell_of(n);
  std::vector<uint32_t> cell_count(static_cast<size_t>(cells) * cells + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const Sum& s = sums_[i];
    const int cx = std::clamp(static_cast<int>(s.x / s.count / layout_.cell_size), 0, cells - 1);
    const int cy = std::clamp(static_cast<int>(s.y / s.count / layout_.cell_size), 0, cells - 1);
    cell_of[i] = static_cast<uint32_t>(cy * cells + cx);
    ++cell_count[cell_of[i] + 1];
  }
  std::partial_sum(cell_count.begin(), cell_count.end(), cell_count.begin());
  tile.cell_start = cell_count;
  tile.x.resize(n);
  tile.y.resize(n);
  tile.z.resize(n);
  tile.count.resize(n);
  tile.voxel.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t slot = cell_count[cell_of[i]]++;
    const Sum& s = sums_[i];
    tile.x[slot] = static_cast<float>(s.x / s.count);
    tile.y[slot] = static_cast<float>(s.y / s.count);
    tile.z[slot] = static_cast<float>(s.z / s.count);
    tile.count[slot] = s.count;
    tile.voxel[slot] = keys_[i];
  }
  return tile;
}

}  // namespace scanforge
