#ifndef SCANFORGE_COMMON_RASTER_GRID_BANDS_H_
#define SCANFORGE_COMMON_RASTER_GRID_BANDS_H_

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "common/raster/grid_source.h"
#include "common/raster/map_layout.h"

namespace scanforge {

// Rows a pass reads at once: a 100 m wide floor at 1 cm is 10 MB a band.
inline constexpr int kBandRows = 256;

// Reads `source` south to north in bands of `band_rows` rows (the last may be shorter) and calls
// visit(row0, rows, cells) with each band's cells, row-major.
template <typename Visit>
absl::Status ForEachBand(const GridSource& source, int band_rows, Visit&& visit) {
  const GridFrame& frame = source.frame();
  if (frame.width <= 0 || frame.height <= 0) return absl::OkStatus();
  std::vector<float> band(static_cast<size_t>(frame.width) * std::min(band_rows, frame.height));
  for (int row0 = 0; row0 < frame.height;) {
    const int rows = std::min(band_rows, frame.height - row0);
    if (absl::Status s = source.Read(0, row0, frame.width, rows, band.data()); !s.ok()) return s;
    visit(row0, rows, band.data());
    row0 += rows;
  }
  return absl::OkStatus();
}

// Calls visit(value) for every cell of `source` with data, in bands of kBandRows rows.
template <typename Visit>
absl::Status ForEachValidCell(const GridSource& source, Visit&& visit) {
  return ForEachBand(source, kBandRows, [&](int, int rows, const float* cells) {
    const size_t count = static_cast<size_t>(rows) * source.frame().width;
    for (size_t i = 0; i < count; ++i) {
      if (std::isfinite(cells[i])) visit(cells[i]);
    }
  });
}

// Calls visit(x, y, cells, stride, cols, rows) for every map pixel of `layout` with the block of
// cells it covers: `rows` rows of `cols` cells, row r at cells + r * stride. The bands are whole
// pixel rows (the smallest multiple of cells_per_pixel that is at least kBandRows rows), so every
// block is aggregated from one read and in the same order as from the whole grid.
template <typename Visit>
absl::Status ForEachMapPixel(const GridSource& source, const MapLayout& layout, Visit&& visit) {
  const GridFrame& frame = source.frame();
  const int64_t cpp = layout.cells_per_pixel;
  const int band_rows =
      static_cast<int>(std::min<int64_t>(frame.height, (kBandRows + cpp - 1) / cpp * cpp));
  const size_t stride = static_cast<size_t>(frame.width);
  return ForEachBand(source, band_rows, [&](int row0, int rows, const float* cells) {
    for (int64_t r = 0; r < rows; r += cpp) {
      const int y = layout.map_height_px - 1 - static_cast<int>((row0 + r) / cpp);
      const int block_rows = static_cast<int>(std::min<int64_t>(cpp, rows - r));
      const float* band_row = cells + static_cast<size_t>(r) * stride;
      for (int x = 0; x < layout.map_width_px; ++x) {
        const int64_t col0 = x * cpp;
        const int block_cols = static_cast<int>(std::min<int64_t>(cpp, frame.width - col0));
        visit(x, y, band_row + col0, stride, block_cols, block_rows);
      }
    }
  });
}

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_GRID_BANDS_H_
