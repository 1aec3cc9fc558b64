#ifndef SCANFORGE_SERVICES_GROUND_FILL_TILED_GAP_FILL_H_
#define SCANFORGE_SERVICES_GROUND_FILL_TILED_GAP_FILL_H_

#include "absl/status/statusor.h"
#include "common/raster/grid_file.h"
#include "common/raster/grid_source.h"
#include "services/ground/fill/byte_grid_file.h"
#include "services/ground/fill/gap_fill.h"

namespace scanforge {

// FillGaps over a grid too large to hold: block by block, each block filled inside a window of
// `halo_cells` around it, so a pass holds `threads` windows of (block + 2 halo)² cells and an
// overview, whatever the floor's size.
//
// Every gap that lies within its block's window (at most halo_cells beyond the block) is filled
// exactly as FillGaps fills it on the whole grid. A larger gap reaches the window's edge; there it
// takes its boundary values from an overview — the grid at 1:overview_factor (or coarser, to stay
// within max_overview_cells), each overview cell the mean of its cells with data, gap-filled by
// FillGaps with the same options — so blocks of one large gap join without a seam but follow the
// overview at their window's edge. Where the overview itself has no data (its gap touches the
// border or exceeds max_hole_area_m2) the fine gap is left empty, as FillGaps leaves it.
//
// The narrow-gap rule's closing is computed first, block by block with ClosingHalo cells around
// each (2 m at 1 cm for the default 2 m width), so it is the whole grid's; it waits in the
// provenance file for the fill, which then writes the codes over it. A narrow gap that runs out
// of a window (the rings of a sparse scan cover the floor) is bounded by the overview at the
// window's edge; whether a gap there is enclosed comes from an overview filled by the enclosed
// rule alone, so a wide gap that opens to the outside through a narrow one is not taken for
// enclosed.
struct TiledGapFillOptions {
  GapFillOptions gaps;
  // Block side. The solver's memory follows the gap cells in a window: with 1024-cell blocks
  // (1536² windows) a large gap on a 112 × 84 m hall took 190 MB a thread; 512 (1024² windows)
  // holds that under half, for 1.8× the window cells per block cell.
  int block_cells = 512;
  // 2.56 m at 1 cm: most holes under pallets, columns and scan shadows fill exactly.
  int halo_cells = 256;
  int overview_factor = 8;  // at least; raised to fit max_overview_cells
  int64_t max_overview_cells = int64_t{4} << 20;
  int threads = 2;
};

// Fills `heights` into `out` and writes every cell's GridProvenance code into `provenance` (both
// of the same frame; every cell written). Stats as FillGaps's: the cell counts from the codes,
// the gaps counted per block (a gap wider than a window may count in each block it reaches);
// seconds over the call.
absl::StatusOr<GapFillStats> FillGapsTiled(const GridSource& heights, GridFile& out,
                                           ByteGridFile& provenance,
                                           const TiledGapFillOptions& options);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_FILL_TILED_GAP_FILL_H_
