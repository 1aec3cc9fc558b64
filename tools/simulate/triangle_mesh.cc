#include "tools/simulate/triangle_mesh.h"

#include "tools/simulate/footprint.h"

namespace scanforge::simulate {

uint32_t TriangleMesh::AddVertex(const Eigen::Vector3d& p) {
  vertices.push_back(p.cast<float>());
  return static_cast<uint32_t>(vertices.size() - 1);
}

void TriangleMesh::AddTriangle(uint32_t a, uint32_t b, uint32_t c, Label label) {
  triangles.push_back({a, b, c});
  labels.push_back(label);
}

void TriangleMesh::AddQuad(uint32_t a, uint32_t b, uint32_t c, uint32_t d, Label label) {
  AddTriangle(a, b, c, label);
  AddTriangle(a, c, d, label);
}

void TriangleMesh::AddPrism(absl::Span<const Eigen::Vector2d> polygon, double z0, double z1,
                            Label label) {
  const auto n = static_cast<uint32_t>(polygon.size());
  const uint32_t bottom = static_cast<uint32_t>(vertices.size());
  for (const Eigen::Vector2d& p : polygon) AddVertex({p.x(), p.y(), z0});
  const uint32_t top = static_cast<uint32_t>(vertices.size());
  for (const Eigen::Vector2d& p : polygon) AddVertex({p.x(), p.y(), z1});
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    AddQuad(bottom + i, bottom + j, top + j, top + i, label);
  }
  // Caps as fans: fine for convex polygons, which is all the scene uses.
  for (uint32_t i = 1; i + 1 < n; ++i) {
    AddTriangle(bottom, bottom + i + 1, bottom + i, label);
    AddTriangle(top, top + i, top + i + 1, label);
  }
}

void TriangleMesh::AddBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max, Label label) {
  const std::vector<Eigen::Vector2d> rectangle = AxisRectangle(min.x(), min.y(), max.x(), max.y());
  AddPrism(rectangle, min.z(), max.z(), label);
}

void TriangleMesh::Append(const TriangleMesh& other) {
  const auto offset = static_cast<uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const std::array<uint32_t, 3>& t : other.triangles) {
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  labels.insert(labels.end(), other.labels.begin(), other.labels.end());
}

}  // namespace scanforge::simulate
