#include "services/ground/analysis/deviation_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/raster/grid_blocks.h"
#include "common/util/parallel_for.h"

namespace scanforge {

int DeviationWindowHalfCells(const GridFrame& frame, double window_m) {
  if (!(frame.resolution > 0) || !std::isfinite(window_m) || window_m <= 0) return 0;
  const double cells = window_m / frame.resolution;
  // Nearest odd width: half = round((cells - 1) / 2), never negative.
  const double half = std::round((cells - 1.0) / 2.0);
  if (half <= 0) return 0;
  return static_cast<int>(std::min(half, 1e9));
}

HeightGrid DeviationMap(const HeightGrid& heights, double window_m) {
  const GridFrame& frame = heights.frame();
  HeightGrid out(frame);
  const int width = frame.width;
  const int height = frame.height;
  if (width <= 0 || height <= 0) return out;
  const int half = DeviationWindowHalfCells(frame, window_m);

  // Reference height: the first finite value; everything is summed relative to it.
  double reference = 0;
  for (float z : heights.values()) {
    if (std::isfinite(z)) {
      reference = z;
      break;
    }
  }

  // Column sums over rows [row - half, row + half] ∩ [0, height).
  std::vector<double> column_sum(static_cast<size_t>(width), 0.0);
  std::vector<int64_t> column_count(static_cast<size_t>(width), 0);
  auto add_row = [&](int row, int sign) {
    for (int col = 0; col < width; ++col) {
      const float z = heights.at(col, row);
      if (!std::isfinite(z)) continue;
      column_sum[col] += sign * (static_cast<double>(z) - reference);
      column_count[col] += sign;
    }
  };
  // Prefix sums along the current row of the column sums, with a leading zero.
  std::vector<double> prefix_sum(static_cast<size_t>(width) + 1, 0.0);
  std::vector<int64_t> prefix_count(static_cast<size_t>(width) + 1, 0);

  for (int row = 0; row < std::min(half, height); ++row) add_row(row, +1);
  for (int row = 0; row < height; ++row) {
    if (row + half < height) add_row(row + half, +1);
    if (row - half - 1 >= 0) add_row(row - half - 1, -1);
    for (int col = 0; col < width; ++col) {
      prefix_sum[col + 1] = prefix_sum[col] + column_sum[col];
      prefix_count[col + 1] = prefix_count[col] + column_count[col];
    }
    for (int col = 0; col < width; ++col) {
      const float z = heights.at(col, row);
      if (!std::isfinite(z)) continue;
      const int lo = std::max(0, col - half);
      const int hi = std::min(width, col + half + 1);
      const int64_t count = prefix_count[hi] - prefix_count[lo];
      if (count <= 0) continue;  // cannot happen: the cell itself is counted
      const double mean = (prefix_sum[hi] - prefix_sum[lo]) / static_cast<double>(count);
      out.at(col, row) = static_cast<float>((static_cast<double>(z) - reference) - mean);
    }
  }
  return out;
}

absl::Status DeviationMapTiled(const GridSource& heights, GridFile& out, double window_m,
                               int threads, int block_cells) {
  const GridFrame& frame = heights.frame();
  if (!(out.frame() == frame)) {
    return absl::InvalidArgumentError(absl::StrCat(out.path(), ": not the height grid's frame"));
  }
  const int half = DeviationWindowHalfCells(frame, window_m);
  const std::vector<GridBlock> blocks = GridBlocks(frame, std::max(1, block_cells));
  return ParallelFor(blocks.size(), threads, [&](size_t i) -> absl::Status {
    const GridBlock& block = blocks[i];
    const GridBlock window = WithHalo(block, half, frame);
    absl::StatusOr<HeightGrid> cells =
        ReadWindow(heights, window.col0, window.row0, window.cols, window.rows);
    if (!cells.ok()) return cells.status();
    const HeightGrid deviation = DeviationMap(*cells, window_m);
    return out.WriteWindow(deviation, window.col0, window.row0, block.col0 - window.col0,
                           block.row0 - window.row0, block.cols, block.rows);
  });
}

}  // namespace scanforge
