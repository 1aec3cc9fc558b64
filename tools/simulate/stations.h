#ifndef SCANFORGE_TOOLS_SIMULATE_STATIONS_H_
#define SCANFORGE_TOOLS_SIMULATE_STATIONS_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "tools/simulate/warehouse.h"

namespace scanforge::simulate {

// Where the tripods stand, in the world xy plane.
struct StationOptions {
  // Explicit positions; each must be on open floor. Empty: an automatic layout.
  std::vector<Eigen::Vector2d> positions;
  // Automatic layouts: count > 0 spreads that many evenly over the open floor; otherwise a grid
  // with `spacing` (m) between stations, each spot nudged to open floor nearby as a surveyor would
  // (or dropped when there is none).
  int count = 0;
  double spacing = 10.0;
  double clearance = 0.6;  // m from anything standing near a tripod in an automatic layout
  // Extra stations on the mezzanine deck, spread over it, after the floor stations.
  int mezzanine_count = 0;
};

absl::StatusOr<std::vector<Eigen::Vector2d>> PlaceStations(const Warehouse& warehouse,
                                                           const StationOptions& options,
                                                           double tripod_height);
// options.mezzanine_count positions on the mezzanine deck, well inside its railings and clear of
// the goods on it; an error when there is no deck or too little of it.
absl::StatusOr<std::vector<Eigen::Vector2d>> PlaceDeckStations(const Warehouse& warehouse,
                                                               const StationOptions& options);

// The scan each moving object is present in: one a person or forklift could plausibly have
// been seen from (1-20 m from the tripod, not on it), drawn at random; -1 when no station fits.
std::vector<int> AssignMovingObjects(const Warehouse& warehouse,
                                     absl::Span<const Eigen::Vector2d> stations, uint64_t seed);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_STATIONS_H_
