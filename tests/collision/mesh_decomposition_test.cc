// Mesh vehicles: the decomposition's hulls cover every mesh vertex, and an L-shaped solid is cut
// into parts that follow it more closely than its one hull.
#include "services/collision/mesh_decomposition.h"

#include "gtest/gtest.h"

namespace scanforge {
namespace {

// An L-shaped prism (2 x 2 with a 1 x 1 notch, 0.5 high) as an OBJ file.
std::string LShapeObj() {
  const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  std::string obj;
  for (double z : {0.0, 0.5}) {
    for (const auto& p : xy)
      obj +=
          "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(z) + "\n";
  }
  // Bottom and top as fans from vertex 0 (the L is star-shaped from there), then the sides.
  for (int i = 1; i < 5; ++i) {
    obj += "f 1 " + std::to_string(i + 2) + " " + std::to_string(i + 1) + "\n";
    obj += "f 7 " + std::to_string(i + 7) + " " + std::to_string(i + 8) + "\n";
  }
  for (int i = 0; i < 6; ++i) {
    const int a = i + 1, b = (i + 1) % 6 + 1;
    obj += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(b + 6) + "\n";
    obj +=
        "f " + std::to_string(a) + " " + std::to_string(b + 6) + " " + std::to_string(a + 6) + "\n";
  }
  return obj;
}

TEST(MeshDecompositionTest, HullsCoverTheMeshAndFollowTheNotch) {
  absl::StatusOr<TriangleMesh> mesh = ReadTriangleMesh(LShapeObj(), "l.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  EXPECT_EQ(mesh->vertices.size(), 12u);
  MeshDecompositionSummary summary;
  absl::StatusOr<std::vector<PartSpec>> parts =
      DecomposeMesh(*mesh, {.max_parts = 8, .voxels = 24, .concavity = 0.05}, &summary);
  ASSERT_TRUE(parts.ok()) << parts.status();
  EXPECT_GE(parts->size(), 2u);
  std::vector<ConvexHull> hulls;
  for (const PartSpec& part : *parts) {
    absl::StatusOr<ConvexHull> hull = BuildConvexHull(part.vertices);
    ASSERT_TRUE(hull.ok()) << part.name;
    hulls.push_back(*std::move(hull));
  }
  // Every vertex of the mesh, and points on its faces, lie in some hull.
  std::vector<Eigen::Vector3d> probes = mesh->vertices;
  for (const std::array<int, 3>& t : mesh->triangles) {
    probes.push_back((mesh->vertices[t[0]] + mesh->vertices[t[1]] + mesh->vertices[t[2]]) / 3);
  }
  for (const Eigen::Vector3d& p : probes) {
    bool covered = false;
    for (const ConvexHull& hull : hulls) covered |= hull.Contains(p);
    EXPECT_TRUE(covered) << p.transpose();
  }
  // The notch's centre is outside: the parts do not fill the L's convex hull.
  bool notch = false;
  for (const ConvexHull& hull : hulls) notch |= hull.Contains({1.6, 1.6, 0.25});
  EXPECT_FALSE(notch);
  EXPECT_NEAR(summary.mesh_volume, 1.5, 0.5);  // voxelized: up to a voxel more all round
  EXPECT_GT(summary.volume_overhead, 0);
  EXPECT_LT(summary.hull_volume, 2.0);  // below the single hull's 2 m³
}

TEST(MeshDecompositionTest, UnreadableMeshIsNamed) {
  absl::StatusOr<TriangleMesh> mesh = ReadTriangleMesh("not a mesh", "truck.stl");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.status().message().find("mesh truck.stl"), std::string::npos);
}

}  // namespace
}  // namespace scanforge
