#ifndef SCANFORGE_COMMON_RASTER_GRID_BLOCKS_H_
#define SCANFORGE_COMMON_RASTER_GRID_BLOCKS_H_

#include <algorithm>
#include <vector>

#include "common/raster/height_grid.h"

namespace scanforge {

// A rectangle of cells of a GridFrame: [col0, col0 + cols) × [row0, row0 + rows).
struct GridBlock {
  int col0 = 0;
  int row0 = 0;
  int cols = 0;
  int rows = 0;

  bool operator==(const GridBlock&) const = default;
};

// `frame` cut into `side` × `side` blocks (those on the north and east edges smaller), row-major.
inline std::vector<GridBlock> GridBlocks(const GridFrame& frame, int side) {
  std::vector<GridBlock> blocks;
  for (int row = 0; row < frame.height; row += side) {
    for (int col = 0; col < frame.width; col += side) {
      blocks.push_back(
          {col, row, std::min(side, frame.width - col), std::min(side, frame.height - row)});
    }
  }
  return blocks;
}

// `block` grown by `halo` cells on every side, clipped to `frame`.
inline GridBlock WithHalo(const GridBlock& block, int halo, const GridFrame& frame) {
  const int col0 = std::max(0, block.col0 - halo), row0 = std::max(0, block.row0 - halo);
  const int col1 = std::min(frame.width, block.col0 + block.cols + halo);
  const int row1 = std::min(frame.height, block.row0 + block.rows + halo);
  return {col0, row0, col1 - col0, row1 - row0};
}

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_GRID_BLOCKS_H_
