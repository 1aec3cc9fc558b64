#ifndef SCANFORGE_SERVICES_COLLISION_SAFETY_ZONE_H_
#define SCANFORGE_SERVICES_COLLISION_SAFETY_ZONE_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "services/collision/oriented_box.h"

namespace scanforge {

// A safety zone (thesis §5.2.1): a star-shaped polygon in the vehicle's xy plane extruded from
// z_min to z_max. Held as the fan of triangles from a point of its kernel, so a point is inside
// when one triangle holds it (boundary included, within kBoundaryTolerance).
class SafetyZone {
 public:
  // INVALID_ARGUMENT when the polygon has fewer than 3 vertices, z_max < z_min, or it is not
  // star-shaped (no point sees every edge from inside: empty kernel, or its vertices do not go
  // round a kernel point once).
  static absl::StatusOr<SafetyZone> Create(std::string name, std::vector<Eigen::Vector2d> polygon,
                                           double z_min, double z_max);

  const std::string& name() const { return name_; }
  const std::vector<Eigen::Vector2d>& polygon() const { return polygon_; }  // counter-clockwise
  double z_min() const { return z_min_; }
  double z_max() const { return z_max_; }
  const Eigen::Vector2d& kernel_point() const { return kernel_; }
  // The zone's box in the vehicle frame.
  const OrientedBox& box() const { return box_; }

  // p in the vehicle frame.
  bool Contains(const Eigen::Vector3d& p) const;

 private:
  std::string name_;
  std::vector<Eigen::Vector2d> polygon_;
  double z_min_ = 0, z_max_ = 0;
  Eigen::Vector2d kernel_;
  // Unit inward normals and offsets of the fan's outer edges: edge i holds q with
  // edge_normal[i].dot(q) >= edge_offset[i] - tolerance.
  std::vector<Eigen::Vector2d> edge_normal_;
  std::vector<double> edge_offset_;
  OrientedBox box_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_SAFETY_ZONE_H_
