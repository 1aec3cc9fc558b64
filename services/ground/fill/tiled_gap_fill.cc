#include "services/ground/fill/tiled_gap_fill.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "common/raster/grid_bands.h"
#include "common/raster/grid_blocks.h"
#include "common/util/parallel_for.h"
#include "services/ground/fill/gap_closing.h"
#include "services/ground/fill/provenance.h"

namespace scanforge {
namespace {

absl::Status Validate(const GridFrame& frame, const GridFile& out, const ByteGridFile& provenance,
                      const TiledGapFillOptions& options) {
  if (!(out.frame() == frame)) {
    return absl::InvalidArgumentError(absl::StrCat(out.path(), ": not the input grid's frame"));
  }
  if (!(provenance.frame() == frame)) {
    return absl::InvalidArgumentError(
        absl::StrCat(provenance.path(), ": not the input grid's frame"));
  }
  if (options.block_cells < 1 || options.halo_cells < 1 || options.overview_factor < 2 ||
      options.max_overview_cells < 1 || options.threads < 1) {
    return absl::InvalidArgumentError(
        "tiled gap fill: block_cells, halo_cells, max_overview_cells and threads must be >= 1, "
        "overview_factor >= 2");
  }
  return absl::OkStatus();
}

// The grid at 1:factor, each cell the mean of the heights under it, filled like the grid; and
// which of its cells hold data once only enclosed gaps are filled (a fine gap running out of a
// window is enclosed beyond it where they do).
struct Overview {
  HeightGrid filled;
  HeightGrid enclosed;  // empty when the options fill enclosed gaps only: `filled` is that
};

absl::StatusOr<Overview> FilledOverview(const GridSource& heights, int factor,
                                        const GapFillOptions& fill) {
  const GridFrame& f = heights.frame();
  GridFrame frame = f;
  frame.resolution = f.resolution * factor;
  frame.width = (f.width + factor - 1) / factor;
  frame.height = (f.height + factor - 1) / factor;
  Overview overview{HeightGrid(frame), HeightGrid()};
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
      if (count[c] > 0) overview.filled.at(c, r) = static_cast<float>(sum[c] / count[c]);
    }
  }
  // max_hole_area_m2 and max_gap_width_m are lengths and areas, so they mean the same on the
  // overview.
  if (fill.max_gap_width_m > 0) {
    overview.enclosed = overview.filled;
    GapFillOptions enclosed = fill;
    enclosed.max_gap_width_m = 0;
    if (absl::Status s = FillGaps(overview.enclosed, enclosed).status(); !s.ok()) return s;
  }
  if (absl::Status s = FillGaps(overview.filled, fill).status(); !s.ok()) return s;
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
// overview's height where their gap is enclosed beyond the window, so that it is bounded there
// instead of being taken for a gap at the grid's border. The others are open edge cells for
// FillGapsInWindow: their gap is not enclosed, and its narrow part takes the overview's height.
void BoundByOverview(const GridFrame& grid, const GridBlock& window, const Overview& overview,
                     int factor, HeightGrid& cells, GapWindow& known) {
  const HeightGrid& enclosed =
      overview.enclosed.values().empty() ? overview.filled : overview.enclosed;
  auto set = [&](int c, int r) {
    float& z = cells.at(c, r);
    if (!std::isnan(z)) return;
    const int col = window.col0 + c, row = window.row0 + r;
    const float height = OverviewAt(overview.filled, factor, col, row);
    if (!std::isnan(OverviewAt(enclosed, factor, col, row))) {
      z = height;
    } else {
      known.open_edge.emplace_back(static_cast<int64_t>(r) * window.cols + c, height);
    }
  };
  const int w = window.cols, h = window.rows;
  // A corner lies on two edges; it is visited once.
  if (window.col0 > 0) {
    for (int r = 0; r < h; ++r) set(0, r);
  }
  if (window.col0 + w < grid.width) {
    for (int r = 0; r < h; ++r) set(w - 1, r);
  }
  if (window.row0 > 0) {
    for (int c = window.col0 > 0; c < w - (window.col0 + w < grid.width); ++c) set(c, 0);
  }
  if (window.row0 + h < grid.height) {
    for (int c = window.col0 > 0; c < w - (window.col0 + w < grid.width); ++c) set(c, h - 1);
  }
}

// Pass 1: the closing of the whole grid, block by block, as 1 / 0 into `narrow`.
absl::Status WriteNarrowGaps(const GridSource& heights, const std::vector<GridBlock>& blocks,
                             double radius_cells, int threads, ByteGridFile& narrow) {
  return ParallelFor(blocks.size(), threads, [&](size_t i) -> absl::Status {
    const GridBlock& block = blocks[i];
    absl::StatusOr<std::vector<uint8_t>> cells = NarrowGapCells(heights, block, radius_cells);
    if (!cells.ok()) return cells.status();
    return narrow.Write(block.col0, block.row0, block.cols, block.rows, cells->data(), block.cols);
  });
}

// Pass 3: the provenance codes from the heights before and after and the closing (which
// `provenance` holds on entry when `closed`), band by band; counts the cells by code.
absl::Status WriteProvenance(const GridSource& heights, const GridFile& out, bool closed,
                             ByteGridFile& provenance, GapFillStats& stats) {
  const GridFrame& frame = heights.frame();
  const size_t band_cells = static_cast<size_t>(frame.width) * kBandRows;
  std::vector<float> before(band_cells), after(band_cells);
  std::vector<uint8_t> codes(band_cells);
  stats.cells_measured = stats.cells_filled = stats.cells_interpolated = 0;
  stats.cells_left_empty = 0;
  for (int row0 = 0; row0 < frame.height; row0 += kBandRows) {
    const int rows = std::min(kBandRows, frame.height - row0);
    if (absl::Status s = heights.Read(0, row0, frame.width, rows, before.data()); !s.ok()) return s;
    if (absl::Status s = out.Read(0, row0, frame.width, rows, after.data()); !s.ok()) return s;
    if (absl::Status s = provenance.Read(0, row0, frame.width, rows, codes.data()); !s.ok()) {
      return s;
    }
    const size_t n = static_cast<size_t>(frame.width) * rows;
    for (size_t i = 0; i < n; ++i) {
      codes[i] =
          ProvenanceOf(!std::isnan(before[i]), !std::isnan(after[i]), closed && codes[i] != 0);
      stats.cells_measured += codes[i] == kProvenanceMeasured;
      stats.cells_interpolated += codes[i] == kProvenanceInterpolated;
      stats.cells_filled += codes[i] >= kProvenanceInterpolated;
      stats.cells_left_empty += codes[i] == kProvenanceNoData;
    }
    if (absl::Status s = provenance.Write(0, row0, frame.width, rows, codes.data(), frame.width);
        !s.ok()) {
      return s;
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<GapFillStats> FillGapsTiled(const GridSource& heights, GridFile& out,
                                           ByteGridFile& provenance,
                                           const TiledGapFillOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const GridFrame& frame = heights.frame();
  if (absl::Status s = Validate(frame, out, provenance, options); !s.ok()) return s;
  int factor = options.overview_factor;
  while (static_cast<int64_t>((frame.width + factor - 1) / factor) *
             ((frame.height + factor - 1) / factor) >
         options.max_overview_cells) {
    factor *= 2;
  }
  absl::StatusOr<Overview> overview = FilledOverview(heights, factor, options.gaps);
  if (!overview.ok()) return overview.status();

  const std::vector<GridBlock> blocks = GridBlocks(frame, options.block_cells);
  const double radius = ClosingRadiusCells(options.gaps.max_gap_width_m, frame.resolution);
  if (options.gaps.max_gap_width_m > 0) {
    if (absl::Status s = WriteNarrowGaps(heights, blocks, radius, options.threads, provenance);
        !s.ok()) {
      return s;
    }
  }
  absl::Mutex mu;
  GapFillStats total;
  absl::Status status = ParallelFor(blocks.size(), options.threads, [&](size_t i) -> absl::Status {
    const GridBlock& block = blocks[i];
    const GridBlock window = WithHalo(block, options.halo_cells, frame);
    absl::StatusOr<HeightGrid> cells =
        ReadWindow(heights, window.col0, window.row0, window.cols, window.rows);
    if (!cells.ok()) return cells.status();
    GapWindow known;
    if (options.gaps.max_gap_width_m > 0) {
      known.narrow.resize(static_cast<size_t>(window.cols) * window.rows);
      if (absl::Status s = provenance.Read(window.col0, window.row0, window.cols, window.rows,
                                           known.narrow.data());
          !s.ok()) {
        return s;
      }
    }
    BoundByOverview(frame, window, *overview, factor, *cells, known);
    // Only the gaps reaching into the block are solved, and only the block is written back (the
    // overview's edge values are the window's, not the grid's).
    const GapScope scope{block.col0 - window.col0, block.row0 - window.row0, block.cols,
                         block.rows};
    absl::StatusOr<GapFillStats> stats = FillGapsInWindow(*cells, options.gaps, scope, known);
    if (!stats.ok()) return stats.status();
    if (absl::Status s = out.WriteWindow(*cells, window.col0, window.row0, scope.col0, scope.row0,
                                         block.cols, block.rows);
        !s.ok()) {
      return s;
    }
    absl::MutexLock lock(&mu);
    total.holes_found += stats->holes_found;
    total.holes_filled += stats->holes_filled;
    total.max_iterations = std::max(total.max_iterations, stats->max_iterations);
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  if (absl::Status s =
          WriteProvenance(heights, out, options.gaps.max_gap_width_m > 0, provenance, total);
      !s.ok())
    return s;
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return total;
}

}  // namespace scanforge
