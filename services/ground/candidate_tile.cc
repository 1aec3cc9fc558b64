#include "services/ground/candidate_tile.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

constexpr int kAxisBits = 21;
constexpr int64_t kAxisMask = (int64_t{1} << kAxisBits) - 1;
constexpr int kZBits = 64 - 2 * kAxisBits;
constexpr int64_t kZBias = int64_t{1} << (kZBits - 1);  // z voxels are signed
constexpr uint32_t kMagic = 0x43545346;                 // "FSTC"

// The scratch file's header; the columns follow it in the order of CandidateTile's members.
struct Header {
  uint32_t magic, points, cell_starts, sources;
  int32_t cells[4];  // cell_x0, cell_y0, cells_x, cells_y
  int32_t tile[2];
  double sizes[3];  // tile, voxel, index cell
};
static_assert(sizeof(Header) == 64);

template <typename T>
void Write(absl::FunctionRef<void(absl::string_view)> write, const std::vector<T>& column) {
  write(absl::string_view(reinterpret_cast<const char*>(column.data()), column.size() * sizeof(T)));
}

template <typename T>
bool Take(absl::FunctionRef<size_t(char*, size_t)> read, size_t n, std::vector<T>& column) {
  column.resize(n);
  return read(reinterpret_cast<char*>(column.data()), n * sizeof(T)) == n * sizeof(T);
}

}  // namespace

int CandidateLayout::cells() const {
  return std::max(1, static_cast<int>(std::ceil(tile_size / cell_size)));
}

int CandidateLayout::voxels_per_side() const {
  return std::max(1, static_cast<int>(std::ceil(tile_size / voxel_size)));
}

VoxelIndex CandidateLayout::IndexOf(double x, double y, double z) const {
  const int64_t last = voxels_per_side() - 1;
  return VoxelIndex{
      std::clamp(static_cast<int64_t>(std::floor((x - origin_x()) / voxel_size)), int64_t{0}, last),
      std::clamp(static_cast<int64_t>(std::floor((y - origin_y()) / voxel_size)), int64_t{0}, last),
      static_cast<int64_t>(std::floor(z / voxel_size))};
}

uint64_t CandidateLayout::Pack(VoxelIndex k) {
  const uint64_t iz = static_cast<uint64_t>(k.z + kZBias) & ((uint64_t{1} << kZBits) - 1);
  return static_cast<uint64_t>(k.x & kAxisMask) |
         static_cast<uint64_t>(k.y & kAxisMask) << kAxisBits | iz << (2 * kAxisBits);
}

VoxelIndex CandidateLayout::Unpack(uint64_t voxel) {
  return VoxelIndex{static_cast<int64_t>(voxel & kAxisMask),
                    static_cast<int64_t>((voxel >> kAxisBits) & kAxisMask),
                    static_cast<int64_t>(voxel >> (2 * kAxisBits)) - kZBias};
}

size_t CandidateTile::bytes() const {
  return sizeof(*this) + size() * (4 * sizeof(float) + sizeof(uint32_t) + sizeof(uint64_t)) +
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
        halo.z_variance.push_back(z_variance[i]);
        halo.voxel.push_back(voxel[i]);
        halo.source.push_back(Source(i));
      }
      halo.cell_start.push_back(static_cast<uint32_t>(halo.z.size()));
    }
  }
  return halo;
}

void CandidateTile::Serialize(absl::FunctionRef<void(absl::string_view)> write) const {
  const Header header{kMagic,
                      static_cast<uint32_t>(size()),
                      static_cast<uint32_t>(cell_start.size()),
                      static_cast<uint32_t>(source.size()),
                      {cell_x0, cell_y0, cells_x, cells_y},
                      {layout.tile.tx, layout.tile.ty},
                      {layout.tile_size, layout.voxel_size, layout.cell_size}};
  write(absl::string_view(reinterpret_cast<const char*>(&header), sizeof(header)));
  Write(write, x);
  Write(write, y);
  Write(write, z);
  Write(write, count);
  Write(write, z_variance);
  Write(write, voxel);
  Write(write, cell_start);
  Write(write, source);
}

absl::StatusOr<CandidateTile> CandidateTile::Parse(
    absl::FunctionRef<size_t(char* out, size_t size)> read) {
  Header header;
  if (read(reinterpret_cast<char*>(&header), sizeof(header)) != sizeof(header)) {
    return absl::DataLossError("candidate tile: truncated header");
  }
  if (header.magic != kMagic) return absl::DataLossError("candidate tile: bad magic");
  CandidateTile out;
  out.layout = {TileCoord{header.tile[0], header.tile[1]}, header.sizes[0], header.sizes[1],
                header.sizes[2]};
  out.cell_x0 = header.cells[0];
  out.cell_y0 = header.cells[1];
  out.cells_x = header.cells[2];
  out.cells_y = header.cells[3];
  const size_t n = header.points;
  char extra;
  if (!Take(read, n, out.x) || !Take(read, n, out.y) || !Take(read, n, out.z) ||
      !Take(read, n, out.count) || !Take(read, n, out.z_variance) || !Take(read, n, out.voxel) ||
      !Take(read, header.cell_starts, out.cell_start) || !Take(read, header.sources, out.source) ||
      read(&extra, 1) != 0) {
    return absl::DataLossError(absl::StrCat("candidate tile ", header.tile[0], ",", header.tile[1],
                                            ": size does not match its ", n, " points"));
  }
  return out;
}

}  // namespace scanforge
