#ifndef SCANFORGE_SERVICES_COLLISION_PATH_CHECK_H_
#define SCANFORGE_SERVICES_COLLISION_PATH_CHECK_H_

#include <functional>
#include <optional>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/statusor.h"
#include "services/collision/environment.h"
#include "services/collision/exchange_json.h"
#include "services/collision/path_poses.h"
#include "services/collision/pose_checker.h"
#include "services/collision/vehicle.h"
#include "services/ground/floor_surface.h"

namespace scanforge {

struct PathCheckOptions {
  PoseOptions poses = {};
  PoseCheckOptions check = {};
  int threads = 1;
  // Asked between chunks of poses; an error (CANCELLED, DEADLINE_EXCEEDED) ends the check.
  std::function<absl::Status()> check_stop = [] { return absl::OkStatus(); };
};

struct PathSummary {
  int64_t poses = 0;
  int64_t poses_in_collision = 0;  // poses with any event (zone, part box or part)
  std::optional<double> first_collision_s;
};

struct PathCheck {
  std::vector<VehiclePose> poses;
  std::vector<PoseResult> results;  // one per pose
  PathSummary summary;
  int64_t corridor_points = 0;  // summed over the segments' corridors
  double corridor_seconds = 0;  // obtaining them (cached: ~0)
  double check_seconds = 0;
};

// The corridor of the poses [begin, end) of one segment for `vehicle` (thesis 5.7).
CorridorBounds SegmentCorridor(const std::vector<VehiclePose>& poses, size_t begin, size_t end,
                               const Vehicle& vehicle, const PoseCheckOptions& options);

// Consecutive poses [begin, end) checked against one corridor.
struct PoseRange {
  size_t begin = 0, end = 0;
};

// The poses' segments, consecutive ones joined while the corridor of the joined poses covers no
// more floor than their own corridors together (a serpentine's aisles, a segment doubling
// back): the tiles are read and the points indexed once for them, not once per segment.
std::vector<PoseRange> CorridorRanges(const std::vector<VehiclePose>& poses, const Vehicle& vehicle,
                                      const PoseCheckOptions& options);

// The zone a segment names on `vehicle`; INVALID_ARGUMENT naming the segment when the vehicle
// has none of that name. nullptr for a segment without zone.
absl::StatusOr<const SafetyZone*> SegmentZone(const Vehicle& vehicle,
                                              const PathSegmentSpec& segment, int index);

// Checks `vehicle` along `path`: poses on `floor`, each of CorridorRanges against its own
// corridor from `source`, poses checked in parallel; `emit` gets every pose in path order as soon
// as its chunk is done (the gRPC stream sends them on).
absl::Status CheckPathPoses(
    const Vehicle& vehicle, const PathDocument& path, const FloorSurface& floor,
    CorridorSource& source, const PathCheckOptions& options,
    absl::FunctionRef<absl::Status(size_t index, const VehiclePose&, const PoseResult&)> emit,
    PathCheck* totals);

// The same, collecting every pose and result.
absl::StatusOr<PathCheck> CheckPath(const Vehicle& vehicle, const PathDocument& path,
                                    const FloorSurface& floor, CorridorSource& source,
                                    const PathCheckOptions& options);

void AddToSummary(const VehiclePose& pose, const PoseResult& result, PathSummary& summary);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_PATH_CHECK_H_
