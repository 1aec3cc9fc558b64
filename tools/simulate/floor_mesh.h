#ifndef SCANFORGE_TOOLS_SIMULATE_FLOOR_MESH_H_
#define SCANFORGE_TOOLS_SIMULATE_FLOOR_MESH_H_

#include <Eigen/Geometry>

#include "tools/simulate/floor_model.h"
#include "tools/simulate/triangle_mesh.h"

namespace scanforge::simulate {

// Triangulates the floor over `extent` on a rectilinear grid: lines every `spacing` metres plus
// one on every break of the model, so sections, the ramp, joints and cracks are exact and only
// the curved bumps and gutter are approximated. Ramp cells and the dock pit's sides are labelled
// kRamp, the rest (the pit's bottom too) kFloor.
// Returns the lowest vertex height, which walls and columns reach down below.
double AddFloorMesh(const FloorModel& floor, const Eigen::AlignedBox2d& extent, double spacing,
                    TriangleMesh* mesh);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_FLOOR_MESH_H_
