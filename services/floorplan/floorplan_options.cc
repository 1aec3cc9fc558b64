#include "services/floorplan/floorplan_options.h"

#include "absl/strings/str_cat.h"

namespace scanforge {

absl::Status ValidateFloorplanOptions(const FloorplanOptions& o) {
  auto bad = [](absl::string_view field, double value, absl::string_view why) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": ", value, " ", why));
  };
  if (!(o.voxel_size >= 0.005 && o.voxel_size <= 1))
    return bad("voxel", o.voxel_size, "m: 0.005 to 1");
  if (o.height_limits.empty()) {
    return absl::InvalidArgumentError("height_limits: at least one height limit");
  }
  for (double limit : o.height_limits) {
    if (!(limit > o.voxel_size)) {
      return bad("height_limits", limit,
                 absl::StrCat("m is not above the voxel size r_v = ", o.voxel_size,
                              " m: no voxel lies between f_g + r_v and f_g + the limit (4.1)"));
    }
  }
  if (!(o.structural_fraction > 0 && o.structural_fraction <= 1)) {
    return bad("structural_fraction", o.structural_fraction, "not in (0, 1]");
  }
  if (!(o.closing_m >= 0)) return bad("closing", o.closing_m, "m: must be >= 0");
  if (!(o.region_fill_m2 >= 0)) return bad("region_fill", o.region_fill_m2, "m²: must be >= 0");
  if (!(o.empty_fraction >= 0 && o.empty_fraction <= 1)) {
    return bad("empty_fraction", o.empty_fraction, "not in [0, 1]");
  }
  if (!(o.refine_step_m > 0 && o.refine_step_m <= o.voxel_size)) {
    return bad("refine_step", o.refine_step_m, "m: must be in (0, r_v]");
  }
  if (!(o.snap_factor >= 0)) return bad("snap_factor", o.snap_factor, "must be >= 0");
  if (!(o.simplify_tolerance_m >= 0)) {
    return bad("simplify_tolerance", o.simplify_tolerance_m, "m: must be >= 0");
  }
  if (!(o.moving_witness_range_m > 0)) {
    return bad("moving_witness_range", o.moving_witness_range_m, "m: must be > 0");
  }
  if (o.moving_witnesses < 1) return bad("moving_witnesses", o.moving_witnesses, "below 1");
  if (o.range_image_mib < 16) return bad("range_image_mib", o.range_image_mib, "below 16");
  if (o.saturated_run_voxels < 0) return bad("saturated_run", o.saturated_run_voxels, "below 0");
  if (o.trace_batch_rays < 1) return bad("trace_batch_rays", o.trace_batch_rays, "below 1");
  if (o.subgrid_voxels < 16 || o.subgrid_voxels > 4096) {
    return bad("subgrid_voxels", o.subgrid_voxels, "not in [16, 4096]");
  }
  if (o.threads < 1) return bad("threads", o.threads, "below 1");
  return absl::OkStatus();
}

}  // namespace scanforge
