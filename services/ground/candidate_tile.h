#ifndef SCANFORGE_SERVICES_GROUND_CANDIDATE_TILE_H_
#define SCANFORGE_SERVICES_GROUND_CANDIDATE_TILE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/survey/tile_key.h"

namespace scanforge {

struct VoxelIndex {
  int64_t x, y, z;
};

// Where a tile lies and how its points are cut into voxels and index cells.
struct CandidateLayout {
  TileCoord tile;
  double tile_size = 10;
  double voxel_size = 0.005;
  double cell_size = 0.025;  // radius-query index cell

  // Voxel indices of a tile along x and y are below this (Pack gives each 21 bits).
  static constexpr int64_t kMaxVoxelsPerSide = int64_t{1} << 21;

  double origin_x() const { return tile.tx * tile_size; }
  double origin_y() const { return tile.ty * tile_size; }
  int cells() const;            // index cells per side
  int voxels_per_side() const;  // at most kMaxVoxelsPerSide (GroundSegmentation checks it)
  // The voxel of a world point of this tile: x and y counted from the tile's origin and held
  // inside the tile (a point on its far edge, or a rounding outside it, takes the edge voxel),
  // z from the world's z = 0.
  VoxelIndex IndexOf(double x, double y, double z) const;
  // x, y, z voxel indices packed into 64 bits, and back.
  static uint64_t Pack(VoxelIndex index);
  static VoxelIndex Unpack(uint64_t voxel);
  uint64_t VoxelOf(double x, double y, double z) const { return Pack(IndexOf(x, y, z)); }
};

// Phase 3's output for one survey tile (thesis §3.3.2): the centroids of the voxels holding
// points inside V, sorted into index cells so the neighbourhood phases find points within a
// radius by looking at a few cells.
//
// A halo is the part of a tile that a neighbour's radius queries reach: the points of a
// rectangle of its index cells along one edge or at one corner, with their indices in the whole
// tile (`source`).
struct CandidateTile {
  CandidateLayout layout;
  std::vector<float> x, y;      // relative to the tile's origin
  std::vector<float> z;         // world
  std::vector<uint32_t> count;  // survey points merged into the voxel
  // The variance of their heights (m²): at level floor the scatter of its points about it, the
  // range noise and the registration's offsets between the scans that see it, as measured.
  std::vector<float> z_variance;
  std::vector<uint64_t> voxel;  // CandidateLayout::VoxelOf
  // The index cells held: columns [cell_x0, cell_x0 + cells_x), rows [cell_y0, cell_y0 +
  // cells_y) of the tile's grid (all of it for a whole tile). Points of cell (cx, cy) are
  // [cell_start[c], cell_start[c + 1]) with c = (cy - cell_y0) * cells_x + (cx - cell_x0).
  int cell_x0 = 0, cell_y0 = 0, cells_x = 0, cells_y = 0;
  std::vector<uint32_t> cell_start;
  std::vector<uint32_t> source;  // halos: each point's index in the whole tile; else empty

  size_t size() const { return z.size(); }
  size_t bytes() const;
  double WorldX(uint32_t i) const { return layout.origin_x() + x[i]; }
  double WorldY(uint32_t i) const { return layout.origin_y() + y[i]; }
  uint32_t Source(uint32_t i) const { return source.empty() ? i : source[i]; }

  // The halo this tile shows its neighbour in direction (dx, dy) (each -1, 0 or 1, not both 0):
  // the `depth` cells nearest that neighbour, along the edge or in the corner.
  CandidateTile Halo(int dx, int dy, int depth) const;

  // The scratch format, handed to `write` a piece at a time (a header, then each column) so that
  // a tile goes to disk without a copy of it in memory.
  void Serialize(absl::FunctionRef<void(absl::string_view)> write) const;
  // Reads the scratch format from `read`, which copies up to `size` next bytes into `out` and
  // returns how many it copied (fewer only at the input's end); the columns are read in place.
  static absl::StatusOr<CandidateTile> Parse(
      absl::FunctionRef<size_t(char* out, size_t size)> read);
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_CANDIDATE_TILE_H_
