#ifndef SCANFORGE_BENCH_COLLISION_BENCH_PATH_H_
#define SCANFORGE_BENCH_COLLISION_BENCH_PATH_H_

#include <string>

#include "services/ground/floor_surface.h"

namespace scanforge {

// path.json of a serpentine `length` metres long over `floor`: aisles along x 1.5 m inside
// the floor's grid, joined at their ends, each aisle moved in y until all of it lies on the
// surveyed floor; sampled every `step` metres. No safety zone: FCL has none to compare with.
std::string SerpentinePath(const FloorSurface& floor, double length, double step);

}  // namespace scanforge

#endif  // SCANFORGE_BENCH_COLLISION_BENCH_PATH_H_
