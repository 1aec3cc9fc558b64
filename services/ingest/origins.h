#ifndef SCANFORGE_SERVICES_INGEST_ORIGINS_H_
#define SCANFORGE_SERVICES_INGEST_ORIGINS_H_

#include <Eigen/Core>
#include <string>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// Scanner positions by scan name, for formats that carry no pose (LAS, PLY, PCD, XYZ).
using OriginTable = absl::flat_hash_map<std::string, Eigen::Vector3d>;

// A sidecar of station positions: CSV lines `name,x,y,z` (a header line and '#' comments
// allowed; ';' or tab also separate), or a JSON object {"name": [x, y, z], ...}. Errors name
// `source` and the line.
absl::StatusOr<OriginTable> ParseOrigins(absl::string_view text, absl::string_view source);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_ORIGINS_H_
