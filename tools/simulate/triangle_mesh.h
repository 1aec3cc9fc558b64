#ifndef SCANFORGE_TOOLS_SIMULATE_TRIANGLE_MESH_H_
#define SCANFORGE_TOOLS_SIMULATE_TRIANGLE_MESH_H_

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "absl/types/span.h"
#include "tools/simulate/labels.h"

namespace scanforge::simulate {

// Triangles in world coordinates, each with the ground-truth label of the surface it belongs to.
// Vertices are float because that is what Embree intersects; at warehouse scale (< 1 km) a float
// is exact to well under a micrometre per metre, far below the 1 mm range noise.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<Label> labels;  // one per triangle

  size_t triangle_count() const { return triangles.size(); }

  uint32_t AddVertex(const Eigen::Vector3d& p);
  void AddTriangle(uint32_t a, uint32_t b, uint32_t c, Label label);
  // The quad a, b, c, d (in order around its edge) as two triangles.
  void AddQuad(uint32_t a, uint32_t b, uint32_t c, uint32_t d, Label label);
  // A vertical prism over a convex polygon (xy, counter-clockwise) from z0 up to z1: walls,
  // boxes, drums and every other solid in the scene are one of these.
  void AddPrism(absl::Span<const Eigen::Vector2d> polygon, double z0, double z1, Label label);
  // An axis-aligned box.
  void AddBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max, Label label);
  void Append(const TriangleMesh& other);
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_TRIANGLE_MESH_H_
