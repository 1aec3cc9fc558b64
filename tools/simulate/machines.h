#ifndef SCANFORGE_TOOLS_SIMULATE_MACHINES_H_
#define SCANFORGE_TOOLS_SIMULATE_MACHINES_H_

#include "tools/simulate/random.h"
#include "tools/simulate/scene_builder.h"

namespace scanforge::simulate {

// Production machines on the shop floor: a body, a control cabinet beside it and, for some, a
// conveyor table on legs at working height, with open floor beneath it that a scanner sees only
// at a slant. Labelled kClutter: to a ground segmentation they are objects on the floor.
struct MachineOptions {
  int count = 0;            // placed by rejection sampling; fewer when the hall is full
  double min_length = 1.5;  // body, m
  double max_length = 4.0;
  double min_width = 1.0;
  double max_width = 2.5;
  double min_height = 1.2;
  double max_height = 3.0;
  double conveyor_fraction = 0.5;
  double clearance = 1.0;  // kept free around each: operators and forklifts pass
};

void AddMachines(const MachineOptions& options, Random& rng, SceneBuilder* scene);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_MACHINES_H_
