#include "gateway/http/tile_pyramid.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "common/raster/png_encoder.h"

namespace scanforge::http {
namespace {

// Tiles are made once and cached: a fast level is enough, and a map's tiles are not runs alone
// (hillshades, colour ramps), so zlib's full search.
constexpr PngEncoderOptions kTileEncoding{.compression_level = 3, .run_length = false};

}  // namespace

PyramidInfo PyramidOf(int width, int height, int tile_size) {
  PyramidInfo info{width, height, tile_size, 1};
  for (int side = std::max(width, height); side > tile_size; side = (side + 1) / 2) ++info.levels;
  return info;
}

TilePyramidBuilder::TilePyramidBuilder(int width, int height, int tile_size, EmitFn emit)
    : info_(PyramidOf(width, height, tile_size)), emit_(std::move(emit)) {
  int level_width = width;
  for (int l = 0; l < info_.levels; ++l) {
    Level level;
    level.width = level_width;
    level.band.resize(static_cast<size_t>(level_width) * tile_size * 4);
    levels_.push_back(std::move(level));
    level_width = (level_width + 1) / 2;
  }
}

absl::Status TilePyramidBuilder::AddRow(absl::Span<const uint8_t> rgba) {
  if (rgba.size() != static_cast<size_t>(info_.width) * 4) {
    return absl::InvalidArgumentError(
        absl::StrCat("a row of ", rgba.size(), " bytes for an image ", info_.width, " wide"));
  }
  return Add(0, rgba);
}

std::vector<uint8_t> TilePyramidBuilder::HalveRows(size_t level, absl::Span<const uint8_t> a,
                                                   absl::Span<const uint8_t> b) const {
  const int width = levels_[level].width;
  const int half = levels_[level + 1].width;
  std::vector<uint8_t> out(static_cast<size_t>(half) * 4);
  for (int x = 0; x < half; ++x) {
    const int x0 = 2 * x;
    const int x1 = std::min(2 * x + 1, width - 1);
    for (int c = 0; c < 4; ++c) {
      const int sum = a[x0 * 4 + c] + a[x1 * 4 + c] + b[x0 * 4 + c] + b[x1 * 4 + c];
      out[x * 4 + c] = static_cast<uint8_t>((sum + 2) / 4);
    }
  }
  return out;
}

absl::Status TilePyramidBuilder::Add(size_t level, absl::Span<const uint8_t> rgba) {
  Level& l = levels_[level];
  std::copy(rgba.begin(), rgba.end(),
            l.band.begin() + static_cast<ptrdiff_t>(l.band_rows) * l.width * 4);
  if (++l.band_rows == info_.tile_size) {
    if (absl::Status s = FlushBand(level); !s.ok()) return s;
  }
  if (level + 1 == levels_.size()) return absl::OkStatus();
  if (!l.has_pending) {
    l.pending.assign(rgba.begin(), rgba.end());
    l.has_pending = true;
    return absl::OkStatus();
  }
  l.has_pending = false;
  const std::vector<uint8_t> half = HalveRows(level, l.pending, rgba);
  return Add(level + 1, half);
}

absl::Status TilePyramidBuilder::FlushBand(size_t level) {
  Level& l = levels_[level];
  const int tile = info_.tile_size;
  const int y = l.band_first_row / tile;
  for (int x0 = 0, x = 0; x0 < l.width; x0 += tile, ++x) {
    // A tile is cut from the band in place: its rows lie the band's width apart.
    absl::StatusOr<std::string> png =
        EncodePng(PngPixels{.width = std::min(tile, l.width - x0),
                            .height = l.band_rows,
                            .order = PngPixels::Order::kRgba,
                            .stride = static_cast<size_t>(l.width) * 4,
                            .data = l.band.data() + static_cast<size_t>(x0) * 4},
                  kTileEncoding);
    if (!png.ok()) return png.status();
    if (absl::Status s = emit_(static_cast<int>(level), x, y, *png); !s.ok()) return s;
  }
  l.band_first_row += l.band_rows;
  l.band_rows = 0;
  return absl::OkStatus();
}

absl::Status TilePyramidBuilder::Finish() {
  for (size_t level = 0; level < levels_.size(); ++level) {
    Level& l = levels_[level];
    // An odd last row pairs with itself.
    if (l.has_pending && level + 1 < levels_.size()) {
      l.has_pending = false;
      const std::vector<uint8_t> half = HalveRows(level, l.pending, l.pending);
      if (absl::Status s = Add(level + 1, half); !s.ok()) return s;
    }
    if (l.band_rows > 0) {
      if (absl::Status s = FlushBand(level); !s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

}  // namespace scanforge::http
