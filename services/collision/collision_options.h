#ifndef SCANFORGE_SERVICES_COLLISION_COLLISION_OPTIONS_H_
#define SCANFORGE_SERVICES_COLLISION_COLLISION_OPTIONS_H_

#include "absl/status/statusor.h"
#include "scanforge/v1/collision.pb.h"
#include "services/collision/corridor_sources.h"
#include "services/collision/mesh_decomposition.h"
#include "services/collision/path_check.h"

namespace scanforge {

// Everything a collision check runs with; the defaults are CollisionParams' declared ones.
struct CollisionOptions {
  // A job's threads: two, as the other services' jobs.
  CollisionOptions() {
    path.threads = 2;
    corridor.threads = 2;
  }

  PathCheckOptions path;
  CorridorOptions corridor;
  double floor_resolution = 0.05;
  MeshDecompositionOptions decomposition;
};

// `params` with 0 / empty meaning the default; INVALID_ARGUMENT naming a field out of range.
absl::StatusOr<CollisionOptions> CollisionOptionsFromParams(const v1::CollisionParams& params);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_COLLISION_OPTIONS_H_
