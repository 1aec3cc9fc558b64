#include "services/ground/fill/tiled_gap_fill.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "common/raster/grid_blocks.h"
#include "common/util/parallel_for.h"

namespace scanforge {
namespace {

absl::Status Validate(const GridFrame& frame, const GridFile& out,
                      const TiledGapFillOptions& options) {
  if (!(out.frame() == frame)) {
    return absl::InvalidArgumentError(absl::StrCat(out.path(), ": not the input grid's frame"));
  }
  if (options.block_cells < 1 || options.halo_cells < 1 || options.overview_factor < 2 ||
      options.max_overview_cells < 1 || options.threads < 1) {
    return absl::InvalidArgumentError(
        "tiled gap fill: block_cells, halo_cells, max_overview_cells and threads must be >= 1, "
        "overview_factor >= 2");
  }
  return absl::OkStatus();
}

// The grid at 1:factor, each cell the mean of the heights under it, filled like the grid.
absl::StatusOr<HeightGrid> FilledOverview(const GridSource& heights, int factor,
                                          const GapFillOptions& fill) {
  const GridFrame& f = heights.frame();
  GridFrame frame = f;
  frame.resolution = f.resolution * factor;
  frame.width = (f.width + factor - 1) / factor;
  frame.height = (f.height + factor - 1) / factor;
  HeightGrid overview(frame);
  std::vector<double> sum(frame.width);
  std::vector<int> count(frame.width);
  for (int r = 0; r < frame.height; ++r) {
    absl::StatusOr<HeightGrid> band = ReadWindow(heights, 0, r * factor, f.width, factor);
    if (!band.ok()) return band.status();
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(count.begin(), count.end(), 0);
    for (int row = 0; row < factor; ++row) {
      for (int col = 0; col < f.width; ++col) {
        const float z = band->at(col, row);
        if (std::isnan(z)) continue;
        sum[col / factor] += z;
        ++count[col / factor];
      }
    }
    for (int c = 0; c < frame.width; ++c) {
      if (count[c] > 0) overview.at(c, r) = static_cast<float>(sum[c] / count[c]);
    }
  }
  // max_hole_area_m2 is an area, so it means the same on the overview.
  absl::StatusOr<GapFillStats> stats = FillGaps(overview, fill);
  if (!stats.ok()) return stats.status();
  return overview;
}

// The overview's height at the centre of cell (col, row) of the fine grid: bilinear between the
// overview cells around it that have data, NaN when none has.
float OverviewAt(const HeightGrid& overview, int factor, int col, int row) {
  const double u = (col + 0.5) / factor - 0.5, v = (row + 0.5) / factor - 0.5;
  const int c0 = static_cast<int>(std::floor(u)), r0 = static_cast<int>(std::floor(v));
  const double fu = u - c0, fv = v - r0;
  double sum = 0, weight = 0;
  for (int dr = 0; dr <= 1; ++dr) {
    for (int dc = 0; dc <= 1; ++dc) {
      const int c = std::clamp(c0 + dc, 0, overview.width() - 1);
      const int r = std::clamp(r0 + dr, 0, overview.height() - 1);
      const float z = overview.at(c, r);
      if (std::isnan(z)) continue;
      const double w = (dc ? fu : 1 - fu) * (dr ? fv : 1 - fv) + 1e-9;
      sum += w * z;
      weight += w;
    }
  }
  return weight > 0 ? static_cast<float>(sum / weight) : HeightGrid::kNoData;
}

// Gives the window's edge cells without data that lie inside the grid (not on its border) the
// overview's height, so a gap running out of the window is bounded there instead of being taken
// for a gap at the grid's border.
void BoundByOverview(const GridFrame& grid, const GridBlock& window, const HeightGrid& overview,
                     int factor, HeightGrid& cells) {
  auto set = [&](int c, int r) {
    float& z = cells.at(c, r);
    if (std::isnan(z)) z = OverviewAt(overview, factor, window.col0 + c, window.row0 + r);
  };
  const int w = window.cols, h = window.rows;
  if (window.col0 > 0) {
    for (int r = 0; r < h; ++r) set(0, r);
  }
  if (window.col0 + w < grid.width) {
    for (int r = 0; r < h; ++r) set(w - 1, r);
  }
  if (window.row0 > 0) {
    for (int c = 0; c < w; ++c) set(c, 0);
  }
  if (window.row0 + h < grid.height) {
    for (int c = 0; c < w; ++c) set(c, h - 1);
  }
}

}  // namespace

absl::StatusOr<GapFillStats> FillGapsTiled(const GridSource& heights, GridFile& out,
                                           const TiledGapFillOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const GridFrame& frame = heights.frame();
  if (absl::Status s = Validate(frame, out, options); !s.ok()) return s;
  int factor = options.overview_factor;
  while (static_cast<int64_t>((frame.width + factor - 1) / factor) *
             ((frame.height + factor - 1) / factor) >
         options.max_overview_cells) {
    factor *= 2;
  }
  absl::StatusOr<HeightGrid> overview = FilledOverview(heights, factor, options.gaps);
  if (!overview.ok()) return overview.status();

  const std::vector<GridBlock> blocks = GridBlocks(frame, options.block_cells);
  absl::Mutex mu;
  GapFillStats total;
  absl::Status status = ParallelFor(blocks.size(), options.threads, [&](size_t i) -> absl::Status {
    const GridBlock& block = blocks[i];
    const GridBlock window = WithHalo(block, options.halo_cells, frame);
    absl::StatusOr<HeightGrid> cells =
        ReadWindow(heights, window.col0, window.row0, window.cols, window.rows);
    if (!cells.ok()) return cells.status();
    BoundByOverview(frame, window, *overview, factor, *cells);
    // Only the gaps reaching into the block are solved, and only the block is written back (the
    // overview's edge values are the window's, not the grid's).
    const GapScope scope{block.col0 - window.col0, block.row0 - window.row0, block.cols,
                         block.rows};
    absl::StatusOr<GapFillStats> stats = FillGaps(*cells, options.gaps, scope);
    if (!stats.ok()) return stats.status();
    if (absl::Status s = out.WriteWindow(*cells, window.col0, window.row0, scope.col0, scope.row0,
                                         block.cols, block.rows);
        !s.ok()) {
      return s;
    }
    absl::MutexLock lock(&mu);
    total.holes_found += stats->holes_found;
    total.holes_filled += stats->holes_filled;
    total.cells_filled += stats->cells_filled;
    total.cells_left_empty += stats->cells_left_empty;
    total.max_iterations = std::max(total.max_iterations, stats->max_iterations);
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return total;
}

}  // namespace scanforge
