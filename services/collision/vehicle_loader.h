#ifndef SCANFORGE_SERVICES_COLLISION_VEHICLE_LOADER_H_
#define SCANFORGE_SERVICES_COLLISION_VEHICLE_LOADER_H_

#include <functional>
#include <string>

#include "absl/status/statusor.h"
#include "services/collision/exchange_json.h"
#include "services/collision/mesh_decomposition.h"
#include "services/collision/vehicle.h"

namespace scanforge {

// The bytes of the mesh file a vehicle.json names (read from disk by the CLI, sent in the params
// by a job or an RPC).
using MeshLoader = std::function<absl::StatusOr<std::string>(const std::string& mesh)>;

// The vehicle `document` describes: its parts, or its mesh loaded and decomposed.
absl::StatusOr<Vehicle> LoadVehicle(const VehicleDocument& document, const MeshLoader& meshes,
                                    const MeshDecompositionOptions& decomposition);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_VEHICLE_LOADER_H_
