#include "services/collision/vehicle_loader.h"

#include "absl/strings/str_cat.h"

namespace scanforge {

absl::StatusOr<Vehicle> LoadVehicle(const VehicleDocument& document, const MeshLoader& meshes,
                                    const MeshDecompositionOptions& decomposition) {
  if (document.mesh.empty()) return BuildVehicle(document.name, document.parts, document.zones);
  const auto named = [&](const absl::Status& s) {
    return absl::Status(s.code(), absl::StrCat("vehicle '", document.name, "': ", s.message()));
  };
  absl::StatusOr<std::string> bytes = meshes(document.mesh);
  if (!bytes.ok()) return named(bytes.status());
  absl::StatusOr<TriangleMesh> mesh = ReadTriangleMesh(*bytes, document.mesh);
  if (!mesh.ok()) return named(mesh.status());
  MeshDecompositionSummary summary{.mesh = document.mesh};
  absl::StatusOr<std::vector<PartSpec>> parts = DecomposeMesh(*mesh, decomposition, &summary);
  if (!parts.ok()) return named(parts.status());
  absl::StatusOr<Vehicle> vehicle = BuildVehicle(document.name, *parts, document.zones);
  if (!vehicle.ok()) return vehicle.status();
  vehicle->mesh = summary;
  return vehicle;
}

}  // namespace scanforge
