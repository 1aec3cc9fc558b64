#ifndef SCANFORGE_SERVICES_GROUND_GROUND_OPTIONS_H_
#define SCANFORGE_SERVICES_GROUND_GROUND_OPTIONS_H_

#include <algorithm>
#include <cstdint>

#include "absl/status/status.h"
#include "services/ground/virtual_point_filter.h"
#include "services/ground/virtual_points.h"

namespace scanforge {

// Every parameter of the ground segmentation (thesis §3.3), in one place, defaulted as in the
// thesis where it gives a value. I_max (virtual_point_filter.max_slope) is shared by phases 2-5.
struct GroundOptions {
  // Phase 1 (§3.3.1): virtual points from the near-station height histograms.
  VirtualPointOptions virtual_points;
  // Phase 2 (§3.3.1): outlier removal; max_slope is I_max = 0.02.
  VirtualPointFilterOptions virtual_point_filter;

  // Ramps, dock levellers, gutters' flanks (ours; chapter 4 "makes no assumption about the
  // maximal allowed slope of the ground"). I_max stays the thesis's test between stations
  // (phase 2) and the floor's overall rise between them; on top of it the floor may climb
  // ramps as steep as max_floor_slope by up to max_ramp_rise (phase 3's cones), the normal filter
  // keeps surfaces within atan(max(ν I_max, 2 max_floor_slope)) of level, and the region grow
  // steps to a point when the step is no steeper than max_floor_slope and no higher than
  // max_floor_step: pallets, boxes, beams, truck beds and decks stand on faces far higher than
  // that; and it takes the steeper step only onto a point whose own plane leans past the thesis's
  // θ_max (a ramp's surface): a wall's or a box's foot fits level (the crease refit) and is
  // reached only within I_max. max_floor_slope = I_max gives the thesis's method.
  double max_floor_slope = 0.15;
  double max_floor_step = 0.03;
  double max_ramp_rise = 0.5;

  // Phase 3 (§3.3.2): points inside the double cones are kept and merged into cubic voxels of
  // this edge (the thesis's 5 mm down-sampling); each voxel becomes its centroid.
  double voxel_size = 0.005;

  // Phase 4 (§3.3.3): plane fits over this radius; a point whose normal leans more than
  // θ_max = atan(ν I_max) from z is dropped (3.8). ν = 5.
  double normal_radius = 0.05;
  double normal_nu = 5;
  // A fit needs this many neighbours (itself included) spread over a plane; points with fewer,
  // or with collinear neighbours, have no reliable normal and are left to the region grow.
  int normal_min_neighbours = 5;
  // A point whose fit leans past θ_max is refitted over the neighbours within θ_max of level
  // from it, plus this noise allowance (m), before it is dropped: at the crease between floor
  // and a wall the sphere holds both (our addition; the thesis's plain fit loses that floor).
  double normal_crease_margin = 0.002;

  // Phase 5 (§3.3.4): region growing over points closer than τ = 5 cm (3.10), from seeds found
  // within Δ_xy of each virtual point (3.9).
  double grow_radius = 0.05;
  // Phase 5 (ours): on a survey whose farthest rings lie farther apart than grow_radius steps,
  // the step at a place is grow_ring_factor × the finest ring spacing a station gives there,
  // between grow_radius and sparse_grow_radius (GrowStepMap: far from every station). 0 (or
  // not above grow_radius): grow_radius everywhere, as the thesis.
  double sparse_grow_radius = 0;
  double grow_ring_factor = 2.5;

  // Classification of the survey points: each takes its voxel's verdict, except in a ground
  // voxel where something not ground rises beside or above it (a wall's or a box's foot, whose
  // lowest millimetres share the voxel with the floor). There a point is floor only within
  // wall_foot_sigmas × √(wall_foot_tolerance² + σ_z²) above the floor plane fitted over the
  // other ground voxels within wall_foot_floor_radius (m), σ_z being its range noise projected
  // on z. The tolerance (m, 1σ) is the fitted plane's own error and the slab's roughness under
  // it; 2.5σ gives up under 1 % of the floor points at such feet (2σ lost twice as many on the
  // matrix's dense rows and kept out only a few more of the risers' points).
  double wall_foot_tolerance = 0.0005;
  double wall_foot_sigmas = 2.5;
  // Below that height, where the riser's voxels line up into a face (a wall's or a box's
  // side), a point off the face by less than wall_face_sigmas × √(wall_foot_tolerance² +
  // σ_h²), σ_h its range noise projected on the horizontal, is the face's lowest millimetres.
  // The floor beside a face is nearly as dense there as the face's foot, so the band is
  // narrow: on the matrix's 2.5 mrad row (2080 risers' points taken for floor, 590 floor
  // points lost by the height test alone) 0.5σ kept out 1100 of those points for 523 more
  // floor points, 0.7σ 1391 for 739, 0.85σ 1548 for 906. 0: the height test alone.
  double wall_face_sigmas = 0.7;
  double wall_foot_floor_radius = 0.025;
  // The scanner's range noise, 1σ = range_noise + range_noise_per_m × range (a datasheet's
  // "1 mm + 10 ppm"): along a steep ray it is height noise, along a grazing one barely any.
  double range_noise = 0.001;
  double range_noise_per_m = 1e-5;

  // Phase 6 (§3.3.5): the height grid's cell (Δ_r, 1 cm), the lowest ground point per cell.
  double grid_resolution = 0.01;

  // Worker threads for the parallel phases.
  int threads = 2;
  // Down-sampled tiles kept in memory for the neighbourhood phases; the rest wait on local
  // disk, so memory stays flat in the survey size.
  int64_t tile_cache_bytes = int64_t{768} << 20;

  double max_slope() const { return virtual_point_filter.max_slope; }
  // The slope the floor may have locally (phases 3-5): never below I_max.
  double floor_slope() const { return std::max(max_floor_slope, max_slope()); }
  // The longest step of phase 5, and the largest radius phases 4 and 5 query (the tiles' halos).
  double max_grow_step() const { return std::max(grow_radius, sparse_grow_radius); }
  double query_radius() const { return std::max(normal_radius, max_grow_step()); }
  absl::Status Validate() const;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_GROUND_OPTIONS_H_
