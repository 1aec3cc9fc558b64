#include "services/collision/vehicle.h"

#include <cmath>

#include "absl/container/flat_hash_set.h"
#include "absl/strings/str_cat.h"

namespace scanforge {

const SafetyZone* Vehicle::FindZone(absl::string_view zone_name) const {
  for (const SafetyZone& zone : zones) {
    if (zone.name() == zone_name) return &zone;
  }
  return nullptr;
}

OrientedBox Vehicle::Extent(const SafetyZone* zone) const {
  OrientedBox box = tree.nodes[tree.root].box;
  if (zone != nullptr) box = EnclosingBox(box, zone->box());
  return box;
}

absl::StatusOr<Vehicle> BuildVehicle(std::string name, const std::vector<PartSpec>& parts,
                                     const std::vector<SafetyZoneSpec>& zones) {
  if (parts.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("vehicle '", name, "': has no parts"));
  }
  Vehicle vehicle;
  vehicle.name = std::move(name);
  absl::flat_hash_set<std::string> part_names;
  std::vector<OrientedBox> boxes;
  for (const PartSpec& spec : parts) {
    if (!part_names.insert(spec.name).second) {
      return absl::InvalidArgumentError(
          absl::StrCat("vehicle '", vehicle.name, "': part '", spec.name, "' given twice"));
    }
    absl::StatusOr<ConvexHull> hull = BuildConvexHull(spec.vertices);
    if (!hull.ok()) {
      return absl::FailedPreconditionError(absl::StrCat("vehicle '", vehicle.name, "': part '",
                                                        spec.name, "': ", hull.status().message()));
    }
    const OrientedBox box = FitOrientedBox(hull->vertices);
    VehiclePart part{.name = spec.name, .hull = *std::move(hull), .box = box};
    for (const Eigen::Vector3d& v : part.hull.vertices) {
      vehicle.reach = std::max(vehicle.reach, v.norm());
    }
    boxes.push_back(part.box);
    vehicle.parts.push_back(std::move(part));
  }
  vehicle.tree = BuildObbTree(boxes);
  absl::flat_hash_set<std::string> zone_names;
  for (const SafetyZoneSpec& spec : zones) {
    if (!zone_names.insert(spec.name).second) {
      return absl::InvalidArgumentError(
          absl::StrCat("vehicle '", vehicle.name, "': safety zone '", spec.name, "' given twice"));
    }
    absl::StatusOr<SafetyZone> zone =
        SafetyZone::Create(spec.name, spec.polygon, spec.z_min, spec.z_max);
    if (!zone.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("vehicle '", vehicle.name, "': ", zone.status().message()));
    }
    for (const Eigen::Vector2d& v : zone->polygon()) {
      vehicle.reach =
          std::max(vehicle.reach,
                   std::hypot(v.norm(), std::max(std::abs(spec.z_min), std::abs(spec.z_max))));
    }
    vehicle.zones.push_back(*std::move(zone));
  }
  return vehicle;
}

}  // namespace scanforge
