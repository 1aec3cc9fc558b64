#include "services/ground/fill/gap_closing.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

constexpr double kMaxRadiusCells = 16384;

// Marks in `out` (region.cols × region.rows) the cells of `region` within the disk around some
// feature cell of the w × h domain `feature`. A disk is a stack of row runs, so each cell's
// distance to the nearest feature along its row (one forward and one backward sweep) tells which
// runs reach it: a feature dx columns away covers half_width[dx] rows up and down. That makes the
// dilation exact and linear in the cells, whatever the radius (the separable squared-distance
// transform, cut at the radius).
void Dilate(const std::vector<uint8_t>& feature, int w, int h, const std::vector<int>& half_width,
            const GridBlock& region, std::vector<uint8_t>& out) {
  const int reach = static_cast<int>(half_width.size()) - 1;
  const int far = reach + 1;
  const int r0 = std::max(0, region.row0 - reach);
  const int r1 = std::min(h, region.row0 + region.rows + reach);
  // Distance along the row to the nearest feature, `far` when beyond the disk; only the region's
  // columns are kept.
  std::vector<int> dx(static_cast<size_t>(r1 - r0) * region.cols);
  std::vector<int> line(w);
  for (int r = r0; r < r1; ++r) {
    const uint8_t* f = feature.data() + static_cast<size_t>(r) * w;
    int last = -far - 1;
    for (int c = 0; c < w; ++c) {
      if (f[c]) last = c;
      line[c] = std::min(far, c - last);
    }
    last = w + far + 1;
    for (int c = w - 1; c >= 0; --c) {
      if (f[c]) last = c;
      line[c] = std::min(line[c], std::min(far, last - c));
    }
    std::copy(line.begin() + region.col0, line.begin() + region.col0 + region.cols,
              dx.begin() + static_cast<size_t>(r - r0) * region.cols);
  }
  out.assign(static_cast<size_t>(region.cols) * region.rows, 0);
  std::vector<int> cover(region.rows + 1);
  for (int c = 0; c < region.cols; ++c) {
    std::fill(cover.begin(), cover.end(), 0);
    for (int r = r0; r < r1; ++r) {
      const int d = dx[static_cast<size_t>(r - r0) * region.cols + c];
      if (d > reach) continue;
      const int lo = std::max(r - half_width[d], region.row0) - region.row0;
      const int hi = std::min(r + half_width[d], region.row0 + region.rows - 1) - region.row0;
      if (lo > hi) continue;
      ++cover[lo];
      --cover[hi + 1];
    }
    int covered = 0;
    for (int r = 0; r < region.rows; ++r) {
      covered += cover[r];
      out[static_cast<size_t>(r) * region.cols + c] = covered > 0;
    }
  }
}

}  // namespace

int ClosingHalo(double radius_cells) { return 2 * static_cast<int>(std::floor(radius_cells)); }

absl::StatusOr<std::vector<uint8_t>> NarrowGapCells(const GridSource& heights,
                                                    const GridBlock& block, double radius_cells) {
  if (!std::isfinite(radius_cells) || radius_cells < 0 || radius_cells > kMaxRadiusCells) {
    return absl::InvalidArgumentError(absl::StrCat("closing radius must be in [0, ",
                                                   kMaxRadiusCells, "] cells, got ", radius_cells));
  }
  std::vector<uint8_t> narrow(static_cast<size_t>(block.cols) * block.rows, 0);
  const int reach = static_cast<int>(std::floor(radius_cells));
  if (reach == 0 || narrow.empty()) return narrow;  // a one-cell disk closes nothing
  const double r2 = radius_cells * radius_cells;
  std::vector<int> half_width(reach + 1);
  for (int d = 0; d <= reach; ++d) {
    int k = 0;
    while (static_cast<double>(k + 1) * (k + 1) + static_cast<double>(d) * d <= r2) ++k;
    half_width[d] = k;
  }
  // The window reaches past the grid where the block is at its edge: cells there read as no data,
  // so the erosion sees the plane beyond the grid, and the closing does not grow into the border.
  const int halo = ClosingHalo(radius_cells);
  const int w = block.cols + 2 * halo, h = block.rows + 2 * halo;
  absl::StatusOr<HeightGrid> window =
      ReadWindow(heights, block.col0 - halo, block.row0 - halo, w, h);
  if (!window.ok()) return window.status();
  std::vector<uint8_t> measured(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < measured.size(); ++i) measured[i] = !std::isnan(window->values()[i]);
  window = HeightGrid();  // its memory goes to the masks

  // Dilation over the whole window: near the window's edge it misses data beyond, but those
  // cells are more than the disk's reach from the block, so the erosion below never looks at them.
  std::vector<uint8_t> dilated;
  Dilate(measured, w, h, half_width, {0, 0, w, h}, dilated);
  for (uint8_t& d : dilated) d = !d;
  // Erosion = the complement of the dilated complement, on the block alone.
  std::vector<uint8_t> opened;
  Dilate(dilated, w, h, half_width, {halo, halo, block.cols, block.rows}, opened);
  for (int r = 0; r < block.rows; ++r) {
    for (int c = 0; c < block.cols; ++c) {
      const size_t i = static_cast<size_t>(r) * block.cols + c;
      narrow[i] = !opened[i] && !measured[static_cast<size_t>(r + halo) * w + c + halo];
    }
  }
  return narrow;
}

}  // namespace scanforge
