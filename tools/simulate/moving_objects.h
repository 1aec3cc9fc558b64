#ifndef SCANFORGE_TOOLS_SIMULATE_MOVING_OBJECTS_H_
#define SCANFORGE_TOOLS_SIMULATE_MOVING_OBJECTS_H_

#include <string>
#include <vector>

#include "tools/simulate/footprint.h"
#include "tools/simulate/random.h"
#include "tools/simulate/scene_builder.h"
#include "tools/simulate/triangle_mesh.h"

namespace scanforge::simulate {

// People and forklifts that were somewhere during one scan and gone by the next: the survey
// shows each in exactly one scan, which is what moving-object removal has to find.
struct MovingObjectOptions {
  int count = 8;
  double person_fraction = 0.6;  // the rest are forklifts
  double clearance = 0.5;
};

struct MovingObject {
  std::string kind;  // "person" or "forklift"
  Footprint footprint;
  TriangleMesh mesh;  // labelled kMovingObject
};

// Places them in free floor space; they are not part of the scene's static footprints.
std::vector<MovingObject> PlaceMovingObjects(const MovingObjectOptions& options, Random& rng,
                                             const SceneBuilder& scene);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_MOVING_OBJECTS_H_
