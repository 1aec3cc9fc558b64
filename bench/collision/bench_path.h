#ifndef SCANFORGE_BENCH_COLLISION_BENCH_PATH_H_
#define SCANFORGE_BENCH_COLLISION_BENCH_PATH_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "services/collision/path_poses.h"
#include "services/ground/floor_surface.h"

namespace scanforge {

// path.json of a serpentine `length` metres long over `floor`, sampled every `step` metres:
// aisles along the longer side of the largest axis-aligned rectangle of f_g's cells where a
// pose has a height and a normal (`normal_baseline`, CollisionParams' default), joined at their
// ends. The surveyed floor of a scanned hall is not its grid's frame (racks' footprints, the
// stations' blind disks and unscanned corners have no f_g), so the rectangle is searched, not
// assumed. The path is checked with the service's own PathPoses before it is returned:
// FAILED_PRECONDITION with its error when a sample is still off the floor. No safety zone: FCL
// has none to compare with.
absl::StatusOr<std::string> SerpentinePath(const FloorSurface& floor, double length, double step,
                                           double normal_baseline = 0.25);

// Poses on a grid over the whole of f_g: every `spacing` metres where a pose has a height and a
// normal, at each of `headings` headings evenly round. Unlike the serpentine (whose aisles run
// through clutter), many stand free: the comparison with FCL sees both kinds.
std::vector<VehiclePose> FloorGridPoses(const FloorSurface& floor, double spacing, int headings,
                                        double normal_baseline = 0.25);

}  // namespace scanforge

#endif  // SCANFORGE_BENCH_COLLISION_BENCH_PATH_H_
