#ifndef SCANFORGE_SERVICES_GROUND_FILL_GAP_FILL_H_
#define SCANFORGE_SERVICES_GROUND_FILL_GAP_FILL_H_

#include <cstdint>
#include <limits>

#include "absl/status/statusor.h"
#include "common/raster/height_grid.h"

namespace scanforge {

// Gap filling of a floor height grid (thesis ch. 3: holes under pallets, racks, columns and scan
// shadows are closed after ground segmentation).
//
// A gap is a 4-connected component of no-data (NaN) cells. Each gap that is selected for filling
// gets the discrete harmonic (membrane) surface spanned by the data cells around it: every filled
// cell is the mean of its 4 neighbours, data cells are fixed (Dirichlet) values, and where the gap
// reaches the grid's border the border is a zero-slope (Neumann) edge. Away from the border
// harmonic surfaces reproduce planes exactly, and they never over- or undershoot the surrounding
// data (maximum principle). The linear system of each gap is solved by conjugate gradients
// preconditioned with an aggregation multigrid V-cycle, so the work grows about linearly with the
// number of gap cells.
struct GapFillOptions {
  // Gaps larger than this (m², cells * resolution²) are left empty; 0 fills gaps of any size.
  double max_hole_area_m2 = 0;
  // Whether gaps touching the grid's border are filled too. They are usually the outside of the
  // building, hence false by default.
  bool fill_border_holes = false;
  // Solver stops once the residual's 2-norm fell by this factor (relative to the gap's boundary
  // height variation). In (0, 1).
  double tolerance = 1e-7;
  // Conjugate-gradient iterations per gap at most; a gap that has not converged by then is filled
  // with the last iterate (see GapFillStats::max_iterations). At least 1.
  int max_iterations = 200;
  // Gauss-Seidel sweeps before and after each coarse-grid correction of the V-cycle. In [1, 16].
  int smoothing_sweeps = 1;
};

struct GapFillStats {
  // No-data components considered gaps: those not touching the border, or all of them when
  // fill_border_holes is set.
  int64_t holes_found = 0;
  // Gaps that were filled (found minus those over max_hole_area_m2 and those without any data
  // around them, which only happens for an all no-data grid).
  int64_t holes_filled = 0;
  // Cells that received a height.
  int64_t cells_filled = 0;
  // No-data cells still in the grid afterwards, wherever they are (border components included).
  int64_t cells_left_empty = 0;
  // Largest number of solver iterations any gap took; equal to max_iterations when a gap did not
  // reach the tolerance.
  int max_iterations = 0;
  // Wall time of the call.
  double seconds = 0;
};

// The part of a grid whose gaps a call fills, for a grid that is a window of a larger one
// (FillGapsTiled: a block inside its halo). Gaps without a cell inside are left as they are and
// not counted; a gap counts where its first cell in row-major order lies, and cells_filled /
// cells_left_empty count the cells inside. Default: every cell.
struct GapScope {
  int col0 = 0;
  int row0 = 0;
  int cols = std::numeric_limits<int>::max();
  int rows = std::numeric_limits<int>::max();

  bool Contains(int col, int row) const {
    return col >= col0 && row >= row0 && col - col0 < cols && row - row0 < rows;
  }
};

// Fills the gaps of `grid` in place; data cells are never written. InvalidArgument for bad
// options, a non-positive or non-finite resolution, a value array that does not match the frame,
// more than 2^31 - 1 cells, or an infinite height; the grid is then unchanged.
absl::StatusOr<GapFillStats> FillGaps(HeightGrid& grid, const GapFillOptions& options,
                                      const GapScope& scope = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_FILL_GAP_FILL_H_
