#ifndef SCANFORGE_TOOLS_SIMULATE_CLUTTER_H_
#define SCANFORGE_TOOLS_SIMULATE_CLUTTER_H_

#include "tools/simulate/random.h"
#include "tools/simulate/scene_builder.h"

namespace scanforge::simulate {

// Boxes, drums and loose pallets standing on the floor wherever there is room: they occlude the
// floor and put small planar tops at every height below 1.5 m.
struct ClutterOptions {
  int count = 40;         // placed by rejection sampling; fewer when the hall is full
  double min_size = 0.3;  // box sides, m
  double max_size = 1.6;
  double min_height = 0.2;
  double max_height = 1.5;
  double drum_fraction = 0.2;    // share of drums (r 0.3 m, 0.9 m high)
  double pallet_fraction = 0.2;  // share of loaded pallets
  double clearance = 0.3;        // kept free around each item
};

void AddClutter(const ClutterOptions& options, Random& rng, SceneBuilder* scene);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_CLUTTER_H_
