#ifndef SCANFORGE_SERVICES_GROUND_FILL_GAP_CLOSING_H_
#define SCANFORGE_SERVICES_GROUND_FILL_GAP_CLOSING_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "common/raster/grid_blocks.h"
#include "common/raster/grid_source.h"

namespace scanforge {

// The gaps narrower than a width: the cells that a morphological closing (dilation, then erosion)
// of the measured cells with a disk adds. A closing never reaches past the data's outline (a cell
// is added only where no disk free of data touches it), so it fills between scan rings, a
// station's blind disk and small shadows, but not beyond walls or the survey's edge. The disk is
// the cells {v : |v|² <= radius²} of the grid; the plane beyond the grid has no data.

// The disk's radius in cells for a largest gap width: max_gap_width_m / 2 / resolution.
inline double ClosingRadiusCells(double max_gap_width_m, double resolution) {
  return max_gap_width_m / 2 / resolution;
}

// Cells beyond a block whose data decide the block's closing: the dilation and the erosion each
// reach floor(radius) cells.
int ClosingHalo(double radius_cells);

// For each cell of `block` (row-major, block.cols × block.rows): 1 where the closing of the
// measured (not NaN) cells of `heights` adds it, else 0. Reads the block and ClosingHalo cells
// around it, so the result is the same as on the whole grid. InvalidArgument for a radius that is
// negative, not finite or over 16384 cells.
absl::StatusOr<std::vector<uint8_t>> NarrowGapCells(const GridSource& heights,
                                                    const GridBlock& block, double radius_cells);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_FILL_GAP_CLOSING_H_
