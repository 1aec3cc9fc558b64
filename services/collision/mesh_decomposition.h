#ifndef SCANFORGE_SERVICES_COLLISION_MESH_DECOMPOSITION_H_
#define SCANFORGE_SERVICES_COLLISION_MESH_DECOMPOSITION_H_

#include <array>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "services/collision/vehicle.h"

namespace scanforge {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Reads an OBJ, STL or PLY mesh (assimp) from `bytes`; `name` gives the format by its
// extension and names the mesh in errors.
absl::StatusOr<TriangleMesh> ReadTriangleMesh(const std::string& bytes, const std::string& name);

struct MeshDecompositionOptions {
  int max_parts = 64;
  int voxels = 48;          // along the mesh's longest side
  double concavity = 0.04;  // split while hull volume > (1 + concavity) * voxel volume
};

// An approximate convex decomposition of our own, after V-HACD's idea: the mesh is voxelized
// (surface and enclosed interior) at the simplification's resolution, and the voxel set is cut
// recursively by the axis-aligned plane that most reduces the parts' hull volume in excess of
// their voxels', until each part is convex within `concavity` or `max_parts` is reached. Each
// part's hull is built from its voxels' corners and the mesh vertices in its cell of the cuts,
// so every mesh vertex lies inside some hull. FAILED_PRECONDITION for a mesh without volume.
absl::StatusOr<std::vector<PartSpec>> DecomposeMesh(const TriangleMesh& mesh,
                                                    const MeshDecompositionOptions& options,
                                                    MeshDecompositionSummary* summary);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_MESH_DECOMPOSITION_H_
