#ifndef SCANFORGE_GATEWAY_HTTP_TILE_PYRAMID_H_
#define SCANFORGE_GATEWAY_HTTP_TILE_PYRAMID_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/types/span.h"

namespace scanforge::http {

// The levels of an image for pan and zoom: level 0 is the image at full size, each next level
// half the one before (rounded up), the last the first to fit one tile.
struct PyramidInfo {
  int width = 0;
  int height = 0;
  int tile_size = 256;
  int levels = 1;
};

PyramidInfo PyramidOf(int width, int height, int tile_size);

// Cuts an image given row by row (8-bit RGBA, top first) into the tiles of every level at
// once, holding one band of tile_size rows per level: memory stays at about
// 2 x width x tile_size x 4 bytes, whatever the image's height. Each finished tile goes to
// `emit(level, x, y, png)`. A level's pixel is the mean of the 2 x 2 pixels below it.
class TilePyramidBuilder {
 public:
  using EmitFn = std::function<absl::Status(int level, int x, int y, const std::string& png)>;

  TilePyramidBuilder(int width, int height, int tile_size, EmitFn emit);

  absl::Status AddRow(absl::Span<const uint8_t> rgba);
  // After the last row: the partial bands of every level.
  absl::Status Finish();

  const PyramidInfo& info() const { return info_; }

 private:
  struct Level {
    int width = 0;
    int band_first_row = 0;
    int band_rows = 0;
    std::vector<uint8_t> band;     // tile_size rows of width pixels
    std::vector<uint8_t> pending;  // an even row waiting for its odd partner
    bool has_pending = false;
  };

  absl::Status Add(size_t level, absl::Span<const uint8_t> rgba);
  absl::Status FlushBand(size_t level);
  // The row of `level + 1` from two rows of `level`.
  std::vector<uint8_t> HalveRows(size_t level, absl::Span<const uint8_t> a,
                                 absl::Span<const uint8_t> b) const;

  PyramidInfo info_;
  EmitFn emit_;
  std::vector<Level> levels_;
};

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_TILE_PYRAMID_H_
