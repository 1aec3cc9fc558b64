#ifndef SCANFORGE_SERVICES_GROUND_ANALYSIS_DEVIATION_REGIONS_H_
#define SCANFORGE_SERVICES_GROUND_ANALYSIS_DEVIATION_REGIONS_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "common/raster/grid_source.h"
#include "common/raster/height_grid.h"

namespace scanforge {

struct DeviationRegionOptions {
  // A cell is out of tolerance when |deviation| > tolerance_m. 3 mm is the DIN 18202 Table 3
  // row 4 straightedge limit at 1 m measuring-point distance (row 3: 4 mm), the window the
  // deviation map uses by default, and about three times the height noise of a filled
  // terrestrial-scan grid, so speckle from the scanner rarely crosses it.
  double tolerance_m = 0.003;
  // Regions whose out-of-tolerance cells cover less than this are dropped (after merging).
  // 0.01 m² is a 10 cm × 10 cm patch: smaller ones are noise or debris, not floor to fix.
  double min_region_area_m2 = 0.01;
  // Out-of-tolerance cells whose clearance is at most this join one region (one box on the map).
  // The clearance between two cells is the larger of the gaps between them along x and along y
  // (Chebyshev distance between cell edges); merging is transitive.
  double merge_distance_m = 0.10;
};

// An inclusive block of cells of a GridFrame and the world rectangle it covers (cell edges).
struct CellBox {
  int min_col = 0;
  int min_row = 0;
  int max_col = -1;
  int max_row = -1;
  double min_x = 0;
  double min_y = 0;
  double max_x = 0;
  double max_y = 0;
};

struct DeviationRegion {
  int id = 0;  // 1-based; regions are numbered from the worst (largest max |deviation|) down
  CellBox box;
  int64_t cell_count = 0;  // out-of-tolerance cells in the region
  double area_m2 = 0;      // cell_count × resolution²
  double max_abs_deviation_m = 0;
  double mean_deviation_m = 0;  // signed mean over the region's out-of-tolerance cells
  // The cell with the largest |deviation|, its centre in world coordinates and its signed value.
  int worst_col = 0;
  int worst_row = 0;
  double worst_x = 0;
  double worst_y = 0;
  double worst_deviation_m = 0;
};

// Marked cells [col_begin, col_end) of one row of a GridFrame.
struct CellRun {
  int row = 0;
  int col_begin = 0;
  int col_end = 0;
};

// Groups runs of marked cells into clusters: two marked cells are in the same cluster when a chain
// of marked cells connects them in which consecutive cells' clearance (see
// DeviationRegionOptions::merge_distance_m) is at most `merge_distance_m`; a clearance of 0 means
// 8-connectivity. The clearance is counted in whole cells of `frame` (the largest number of cells
// within `merge_distance_m`, at most 4096). `runs` must be ordered by row, then by column, not
// overlap, and number fewer than 2^31. Returns the cluster of each run, numbered 0, 1, … in the
// order of the clusters' first runs, and sets *count. A union-find over the runs in which each run
// looks back only gap + 1 rows: memory the returned int32 per run (never a label per cell), time
// O(runs × (gap + 2) + pairs of runs within clearance).
std::vector<int32_t> ClusterRuns(const GridFrame& frame, const std::vector<CellRun>& runs,
                                 double merge_distance_m, int* count);

// Extends the cell range of `box` to cover `run` (runs in row-major order); an empty box
// (max_col < min_col) becomes the run's.
void ExtendCellRange(CellBox& box, const CellRun& run);

// The cell box of cells [min_col, max_col] × [min_row, max_row] with its world rectangle.
CellBox MakeCellBox(const GridFrame& frame, int min_col, int min_row, int max_col, int max_row);

// Finds the regions of a deviation map (see DeviationMap) where |deviation| exceeds the tolerance.
// Reads `deviation` in bands of full rows and keeps the out-of-tolerance cells as row runs with
// their statistics: memory O(width × 256 rows + number of runs), independent of the grid's height.
// InvalidArgument for negative or non-finite options; a read error of the source as it is.
absl::StatusOr<std::vector<DeviationRegion>> FindDeviationRegions(
    const GridSource& deviation, const DeviationRegionOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_ANALYSIS_DEVIATION_REGIONS_H_
