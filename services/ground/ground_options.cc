#include "services/ground/ground_options.h"

#include <algorithm>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

absl::Status Positive(const char* name, double value, double max) {
  if (!(value > 0) || value > max) {
    return absl::InvalidArgumentError(
        absl::StrCat(name, ": ", value, " is outside (0, ", max, "]"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status GroundOptions::Validate() const {
  const VirtualPointOptions& vp = virtual_points;
  if (vp.beta < 0 || vp.beta > 1) return absl::InvalidArgumentError("beta: must be in [0, 1]");
  if (vp.neighbour_bins < 1) return absl::InvalidArgumentError("neighbour_bins: must be >= 1");
  if (vp.phi1_deg <= -90 || vp.phi1_deg >= 0) {
    return absl::InvalidArgumentError("phi1: must be in (-90°, 0°), below the horizon");
  }
  for (absl::Status s :
       {Positive("band_width", vp.band_width_deg, 60), Positive("max_slope", max_slope(), 1),
        Positive("same_station", virtual_point_filter.same_station_m, 10),
        Positive("voxel_size", voxel_size, 0.5), Positive("normal_radius", normal_radius, 1),
        Positive("nu", normal_nu, 100), Positive("grow_radius", grow_radius, 1),
        Positive("grid_resolution", grid_resolution, 1),
        Positive("wall_foot_floor_radius", wall_foot_floor_radius, 1),
        Positive("range_noise", range_noise, 0.1),
        Positive("grow_ring_factor", grow_ring_factor, 100)}) {
    if (!s.ok()) return s;
  }
  if (!(sparse_grow_radius >= 0 && sparse_grow_radius <= 5)) {
    return absl::InvalidArgumentError("sparse_grow_radius: must be in [0, 5] m");
  }
  // Classification fits the floor over the tile's halos, which reach as far as phases 4 and 5.
  if (wall_foot_floor_radius + voxel_size > query_radius()) {
    return absl::InvalidArgumentError(
        "wall_foot_floor_radius: plus voxel_size, must not exceed the largest of normal_radius, "
        "grow_radius and sparse_grow_radius");
  }
  if (!(wall_foot_tolerance >= 0 && wall_foot_tolerance <= 0.1)) {
    return absl::InvalidArgumentError("wall_foot_tolerance: must be in [0, 0.1] m");
  }
  if (!(wall_foot_sigmas >= 0 && wall_foot_sigmas <= 10)) {
    return absl::InvalidArgumentError("wall_foot_sigmas: must be in [0, 10]");
  }
  if (!(wall_face_sigmas >= 0 && wall_face_sigmas <= 10)) {
    return absl::InvalidArgumentError("wall_face_sigmas: must be in [0, 10]");
  }
  if (!(range_noise_per_m >= 0 && range_noise_per_m <= 0.01)) {
    return absl::InvalidArgumentError("range_noise_per_m: must be in [0, 0.01]");
  }
  if (!(max_floor_slope >= 0 && max_floor_slope <= 1)) {
    return absl::InvalidArgumentError("max_floor_slope: must be in [0, 1]");
  }
  if (!(max_floor_step > 0 && max_floor_step <= 1)) {
    return absl::InvalidArgumentError("max_floor_step: must be in (0, 1] m");
  }
  if (!(max_ramp_rise >= 0 && max_ramp_rise <= 20)) {
    return absl::InvalidArgumentError("max_ramp_rise: must be in [0, 20] m");
  }
  if (normal_nu < 1) return absl::InvalidArgumentError("nu: must be >= 1 (thesis: ν > 1)");
  if (normal_min_neighbours < 3) {
    return absl::InvalidArgumentError("normal_min_neighbours: a plane needs at least 3 points");
  }
  if (threads < 1 || threads > 256) return absl::InvalidArgumentError("threads: 1 to 256");
  if (tile_cache_bytes < (int64_t{16} << 20)) {
    return absl::InvalidArgumentError("tile_cache_bytes: at least 16 MiB");
  }
  return absl::OkStatus();
}

}  // namespace scanforge
