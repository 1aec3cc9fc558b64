#ifndef SCANFORGE_SERVICES_COLLISION_COLLISIONS_JSON_H_
#define SCANFORGE_SERVICES_COLLISION_COLLISIONS_JSON_H_

#include <string>

#include "absl/strings/string_view.h"
#include "services/collision/path_check.h"
#include "services/collision/vehicle.h"

namespace scanforge {

// "safety_zone", "part_obb", "part": the event kinds of collisions.json.
absl::string_view EventKindName(CollisionEvent::Kind kind);

// collisions.json, the exchange format the CAD plugins read (services/collision/README.md):
//   {"poses": [{"index", "segment", "s", "position": [x, y, z], "rotation": [[3] x 3],
//               "clearance": m | null}],
//    "events": [{"pose", "kind", "zone" | "part", "point": [x, y, z]}],
//    "summary": {"poses", "poses_in_collision", "first_collision_s": s | null}}
std::string CollisionsJson(const Vehicle& vehicle, const PathCheck& check);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_COLLISIONS_JSON_H_
