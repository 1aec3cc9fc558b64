#ifndef SCANFORGE_SERVICES_GROUND_FILL_GAP_FILL_H_
#define SCANFORGE_SERVICES_GROUND_FILL_GAP_FILL_H_

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "common/raster/height_grid.h"

namespace scanforge {

// Gap filling of a floor height grid (thesis ch. 3: holes under pallets, racks, columns and scan
// shadows are closed after ground segmentation).
//
// A gap is a 4-connected component of no-data (NaN) cells. Two rules pick the cells to fill: a gap
// enclosed by data (not touching the grid's border) is filled whole, and elsewhere every cell that
// a closing of the measured cells with a disk of max_gap_width_m / 2 adds (gap_closing.h: between
// the rings a sparse scan leaves, which connect to the outside through occlusion breaks, the
// station's blind disk, small shadows). Each 4-connected group of cells to fill gets the discrete
// harmonic (membrane) surface spanned by the data cells around it: every filled cell is the mean
// of its 4 neighbours, data cells are fixed (Dirichlet) values, and where the group reaches the
// grid's border or cells left empty that edge has zero slope (Neumann). Away from such edges
// harmonic surfaces reproduce planes exactly, and they never over- or undershoot the surrounding
// data (maximum principle). The linear system of each gap is solved by conjugate gradients
// preconditioned with an aggregation multigrid V-cycle, so the work grows about linearly with the
// number of gap cells.
struct GapFillOptions {
  // Enclosed gaps larger than this (m², cells * resolution²) are left empty; 0 fills gaps of any
  // size. The narrow-gap rule below does not look at it.
  double max_hole_area_m2 = 0;
  // The largest width of a gap filled wherever it lies (m): the diameter of the closing's disk. A
  // sparse survey's rings 10-50 cm apart and a 1.5 m tripod's 0.9 m blind radius fit under the
  // default. 0 fills enclosed gaps only.
  double max_gap_width_m = 2;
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
  // Cells that held data.
  int64_t cells_measured = 0;
  // Cells that received a height, by either rule.
  int64_t cells_filled = 0;
  // Of cells_filled, those the closing covers (kProvenanceInterpolated); the rest lie in the wide
  // part of an enclosed gap (kProvenanceFilled).
  int64_t cells_interpolated = 0;
  // No-data cells still in the grid afterwards, wherever they are (border components included).
  int64_t cells_left_empty = 0;
  // Largest number of solver iterations any gap took; equal to max_iterations when a gap did not
  // reach the tolerance.
  int max_iterations = 0;
  // Wall time of the call.
  double seconds = 0;
};

// The part of a window whose gaps FillGapsInWindow fills (FillGapsTiled: a block inside its halo).
// Gaps without a cell inside are left as they are and not counted; a gap counts where its first
// cell in row-major order lies, and the cell counts count the cells inside.
struct GapScope {
  int col0 = 0;
  int row0 = 0;
  int cols = std::numeric_limits<int>::max();
  int rows = std::numeric_limits<int>::max();

  bool Contains(int col, int row) const {
    return col >= col0 && row >= row0 && col - col0 < cols && row - row0 < rows;
  }
};

// Fills the gaps of `grid` in place; data cells are never written. With `provenance`, also sets
// it to the GridProvenance code of every cell (row-major). InvalidArgument for bad options, a
// non-positive or non-finite resolution, a value array that does not match the frame, more than
// 2^31 - 1 cells, or an infinite height; the grid is then unchanged.
absl::StatusOr<GapFillStats> FillGaps(HeightGrid& grid, const GapFillOptions& options,
                                      std::vector<uint8_t>* provenance = nullptr);

// What a window of a larger grid cannot tell from its own cells (FillGapsTiled).
struct GapWindow {
  // One byte a cell (row-major, the window's size; empty: none): 1 where the closing of the whole
  // grid adds the cell (NarrowGapCells). The window's own closing would differ near its edge.
  std::vector<uint8_t> narrow;
  // No-data cells on the window's edge whose gap is not enclosed beyond it: they count as on the
  // grid's border, and where the narrow-gap rule fills them they take the height given (the
  // overview's; NaN: none) as a fixed value, so a narrow gap running out of the window is bounded.
  std::vector<std::pair<int64_t, float>> open_edge;
};

// FillGaps on a window: fills the gaps reaching into `scope`, taking the closing from `known`
// instead of computing it. Errors as FillGaps's, and InvalidArgument for a `known` that does not
// match the window.
absl::StatusOr<GapFillStats> FillGapsInWindow(HeightGrid& window, const GapFillOptions& options,
                                              const GapScope& scope, const GapWindow& known);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_FILL_GAP_FILL_H_
