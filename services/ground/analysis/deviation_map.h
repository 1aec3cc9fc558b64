#ifndef SCANFORGE_SERVICES_GROUND_ANALYSIS_DEVIATION_MAP_H_
#define SCANFORGE_SERVICES_GROUND_ANALYSIS_DEVIATION_MAP_H_

#include "absl/status/status.h"
#include "common/raster/grid_file.h"
#include "common/raster/grid_source.h"
#include "common/raster/height_grid.h"

namespace scanforge {

// The window side used by the customer deliverables unless told otherwise (thesis §2.5.1).
inline constexpr double kDefaultDeviationWindowM = 1.0;

// The number of cells on each side of the centre cell that a square window of `window_m`
// covers: the window is (2 * half + 1) cells wide, the odd width nearest to window_m / resolution
// (at least one cell, so half >= 0).
int DeviationWindowHalfCells(const GridFrame& frame, double window_m);

// Local height deviation: each cell with data gets its height minus the mean height of the cells
// with data in the square window centred on it (clipped at the grid's border; the centre cell
// itself always counts). Cells without data stay NaN. Same frame as `heights`.
//
// O(cells) time and O(width) extra memory: a running sum over the window's rows of each column's
// value and valid count, then a prefix sum along the row, i.e. a summed-area table kept only for
// the band of rows the current window needs. Heights are re-centred on one of them before summing
// so that a floor at 300 m above datum loses no sub-millimetre precision.
HeightGrid DeviationMap(const HeightGrid& heights, double window_m = kDefaultDeviationWindowM);

// DeviationMap of a grid too large to hold, into `out` (same frame), block by block on `threads`
// threads: each block is read with the window's half width around it, so every cell sees the same
// window as on the whole grid. Holds `threads` × (block_cells + window)² cells.
absl::Status DeviationMapTiled(const GridSource& heights, GridFile& out, double window_m,
                               int threads, int block_cells = 1024);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_ANALYSIS_DEVIATION_MAP_H_
