#ifndef SCANFORGE_SERVICES_COLLISION_VEHICLE_H_
#define SCANFORGE_SERVICES_COLLISION_VEHICLE_H_

#include <optional>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "services/collision/convex_hull.h"
#include "services/collision/obb_tree.h"
#include "services/collision/oriented_box.h"
#include "services/collision/safety_zone.h"

namespace scanforge {

// What vehicle.json describes, before any geometry is built. Vehicle frame: x forward, y left,
// z up, metres; the origin is the reference point on the floor.
struct PartSpec {
  std::string name;
  std::vector<Eigen::Vector3d> vertices = {};  // the part is their convex hull
};
struct SafetyZoneSpec {
  std::string name;
  std::vector<Eigen::Vector2d> polygon = {};
  double z_min = 0, z_max = 0;
};

// One convex part of the vehicle with its bounding box (a leaf of the OBB tree).
struct VehiclePart {
  std::string name;
  ConvexHull hull;
  OrientedBox box;
  // Whether p (vehicle frame) is in the part: inside its box and its hull's planes, each within
  // kBoundaryTolerance. The box test keeps the tolerance from growing at sharp vertices.
  bool Contains(const Eigen::Vector3d& p) const { return box.Contains(p) && hull.Contains(p); }
};

// How a mesh vehicle was decomposed (mesh_decomposition.h).
struct MeshDecompositionSummary {
  std::string mesh;
  int64_t mesh_vertices = 0;
  int64_t mesh_triangles = 0;
  int64_t hull_vertices = 0;
  double mesh_volume = 0;      // enclosed by the mesh (m³), from its voxels
  double hull_volume = 0;      // sum of the parts' hulls
  double volume_overhead = 0;  // hull_volume / mesh_volume - 1
};

struct Vehicle {
  std::string name;
  std::vector<VehiclePart> parts;
  std::vector<SafetyZone> zones;
  ObbTree tree;
  // The farthest any part or zone reaches from the reference point (m).
  double reach = 0;
  std::optional<MeshDecompositionSummary> mesh;

  // nullptr when the vehicle has no zone of that name.
  const SafetyZone* FindZone(absl::string_view zone_name) const;
  // The box of the vehicle's parts together with `zone` (may be null), in the vehicle frame.
  OrientedBox Extent(const SafetyZone* zone) const;
};

// Builds hulls, boxes, the OBB tree and the zones. FAILED_PRECONDITION naming the part whose
// vertices span no volume; INVALID_ARGUMENT naming a zone that is not star-shaped, a name given
// twice, or a vehicle without parts.
absl::StatusOr<Vehicle> BuildVehicle(std::string name, const std::vector<PartSpec>& parts,
                                     const std::vector<SafetyZoneSpec>& zones);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_VEHICLE_H_
