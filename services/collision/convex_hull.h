#ifndef SCANFORGE_SERVICES_COLLISION_CONVEX_HULL_H_
#define SCANFORGE_SERVICES_COLLISION_CONVEX_HULL_H_

#include <array>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"

namespace scanforge {

// How far outside a boundary a point may lie and still count as on it (metres): every inside
// test of the collision check (hulls, boxes, zones) uses this one tolerance, so a point on a
// face, edge or vertex is a collision whatever the rounding of the pose transform.
inline constexpr double kBoundaryTolerance = 1e-6;

// A face plane: points p with normal.dot(p) <= offset lie on its inner side; normal is a unit
// vector pointing out of the hull.
struct HullPlane {
  Eigen::Vector3d normal;
  double offset = 0;
};

// A convex polyhedron: the hull of a point set (Qhull), as its vertices, its triangulated faces
// and their planes.
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices
  std::vector<HullPlane> planes;              // one per triangle
  double volume = 0;

  // The greatest signed distance of p beyond a face plane: <= 0 inside, and a lower bound of
  // the distance from p to the hull outside.
  double PlaneDistance(const Eigen::Vector3d& p) const;
  bool Contains(const Eigen::Vector3d& p) const { return PlaneDistance(p) <= kBoundaryTolerance; }
  // The Euclidean distance from p to the hull (0 inside).
  double Distance(const Eigen::Vector3d& p) const;
};

// The convex hull of `points`; FAILED_PRECONDITION when they span no volume (fewer than four,
// or all on one plane or line).
absl::StatusOr<ConvexHull> BuildConvexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_CONVEX_HULL_H_
