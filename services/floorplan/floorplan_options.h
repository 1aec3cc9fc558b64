#ifndef SCANFORGE_SERVICES_FLOORPLAN_FLOORPLAN_OPTIONS_H_
#define SCANFORGE_SERVICES_FLOORPLAN_FLOORPLAN_OPTIONS_H_

#include <vector>

#include "absl/status/status.h"

namespace scanforge {

// What a cell whose voxel column is neither full nor empty enough becomes in the plan image P:
// the thesis's method (the structural elements S, eq. 4.2) or one of its two simplified variants.
enum class UnknownSpace { kStructural, kEmpty, kOccupied };

// Every parameter of the floor plan (thesis §4.2), defaults as in its experiments (§4.3).
struct FloorplanOptions {
  double voxel_size = 0.05;  // r_v, metres: voxel grid and plan image pixel
  // Δ_h per plan, metres above the local floor f_g: one layer H<mm> each (4.1).
  std::vector<double> height_limits = {2.5};
  double structural_fraction = 0.9;  // b_th = structural_fraction · H (§4.2.2)
  double closing_m = 0.20;           // κ: gaps narrower than this are closed
  double region_fill_m2 = 100;       // r_th: empty regions smaller than this are filled
  double empty_fraction = 0.5;       // e_th (4.2)
  UnknownSpace unknown = UnknownSpace::kStructural;
  double refine_step_m = 0.005;  // the polylines are up-sampled to this before (4.3)
  // A vertex moves to its nearest projected point within snap_factor · r_v (4.3: 3√2/2).
  double snap_factor = 2.1213203435596424;
  double simplify_tolerance_m = 0.005;  // no simplified polyline leaves the refined one by more

  // Moving objects ([72], assumed removed by the thesis): a point is dynamic when one of the
  // moving_witnesses stations nearest to it (within moving_witness_range_m) saw through it (its
  // range image) and measured nothing in its voxel or their 26 neighbours (moving_voxels.h).
  bool remove_moving = true;
  double moving_witness_range_m = 40;
  int moving_witnesses = 6;  // the nearest stations asked about each place
  // Memory for every scan's range image, which confirms each such pass (RangeImages); their bin
  // grows where the survey's scans would not fit.
  int range_image_mib = 256;

  // 0: every ray is traced to its origin, jumping across bricks (and cubes of bricks) already
  // all traversed: the exact grid, and on 105 M points two thirds of the tracing time of the
  // stop below (bench/floorplan/README.md). N > 0: a ray stops once it has run through N voxels
  // in a row that other rays had marked empty already (SubgridVoxels::Trace), which leaves a few
  // crossed voxels U (12453 of 148.7 M E voxels there) and cannot jump.
  int saturated_run_voxels = 0;
  int subgrid_voxels = 512;  // sub-grid side in voxels: the ray tracing's unit of memory
  // Whole rays are read from a sub-grid's spill file and traced this many at a time (16 bytes
  // each), so the tracing's memory does not grow with the stations that see a sub-grid; the grid
  // is the same for any batch. The saturated run reads a sub-grid's rays all at once.
  int trace_batch_rays = 1 << 21;
  int threads = 2;
};

// InvalidArgument naming the field that is out of range.
absl::Status ValidateFloorplanOptions(const FloorplanOptions& options);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_FLOORPLAN_OPTIONS_H_
