#include "services/collision/collision_options.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

// `value`, or `fallback` when 0; INVALID_ARGUMENT unless it ends up in [lo, hi].
template <typename T>
absl::StatusOr<T> InRange(absl::string_view field, T value, T fallback, T lo, T hi) {
  const T v = value == 0 ? fallback : value;
  if (!(v >= lo && v <= hi)) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ": ", v, " is out of range [", lo, ", ", hi, "]"));
  }
  return v;
}

}  // namespace

absl::StatusOr<CollisionOptions> CollisionOptionsFromParams(const v1::CollisionParams& params) {
  CollisionOptions options;
  const CollisionOptions d;
  absl::Status error;
  const auto set = [&](auto result, auto* target) {
    if (!result.ok()) {
      if (error.ok()) error = result.status();
      return;
    }
    *target = *result;
  };
  set(InRange("floor_margin", params.floor_margin(), d.corridor.floor_margin, 1e-6, 1.0),
      &options.corridor.floor_margin);
  set(InRange("clearance_cap", params.clearance_cap(), d.path.check.clearance_cap, 1e-3, 10.0),
      &options.path.check.clearance_cap);
  options.path.check.clearance = !params.skip_clearance();
  set(InRange("step", params.step(), d.path.poses.step, 1e-3, 10.0), &options.path.poses.step);
  set(InRange("normal_baseline", params.normal_baseline(), d.path.poses.normal_baseline, 1e-3,
              10.0),
      &options.path.poses.normal_baseline);
  set(InRange("floor_resolution", params.floor_resolution(), d.floor_resolution, 1e-3, 1.0),
      &options.floor_resolution);
  set(InRange("index_cell", params.index_cell(), d.corridor.index_cell, 0.01, 2.0),
      &options.corridor.index_cell);
  set(InRange("threads", params.threads(), d.path.threads, 1, 256), &options.path.threads);
  options.corridor.threads = options.path.threads;
  set(InRange("max_parts", params.max_parts(), d.decomposition.max_parts, 1, 1024),
      &options.decomposition.max_parts);
  set(InRange("voxels", params.voxels(), d.decomposition.voxels, 8, 256),
      &options.decomposition.voxels);
  set(InRange("concavity", params.concavity(), d.decomposition.concavity, 1e-4, 10.0),
      &options.decomposition.concavity);
  if (!error.ok()) return error;
  return options;
}

}  // namespace scanforge
