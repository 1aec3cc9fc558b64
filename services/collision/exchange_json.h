#ifndef SCANFORGE_SERVICES_COLLISION_EXCHANGE_JSON_H_
#define SCANFORGE_SERVICES_COLLISION_EXCHANGE_JSON_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/util/json_value.h"
#include "services/collision/vehicle.h"

namespace scanforge {

// The input files the CAD plugins write (services/collision/README.md has their format), read
// with errors that name the file and the JSON path of the bad value.

// vehicle.json.
struct VehicleDocument {
  std::string name;
  std::vector<PartSpec> parts;
  std::string mesh;  // a triangle mesh to decompose instead of parts; empty: none
  std::vector<SafetyZoneSpec> zones;
};

enum class TravelDirection { kForward, kBackward };

// One segment of path.json: a line sampled every `step`, or a curve given by its samples.
struct PathSegmentSpec {
  enum class Type { kLine, kCurve };
  Type type = Type::kLine;
  std::vector<Eigen::Vector2d> points = {};  // a line's from and to; a curve's samples
  std::string safety_zone = {};              // empty: none
  TravelDirection direction = TravelDirection::kForward;
};

// path.json.
struct PathDocument {
  double step = 0;  // 0: not given
  std::vector<PathSegmentSpec> segments = {};
};

// A layout for the collision job: several vehicles, and paths each driven by one of them.
//   {"vehicles": [<vehicle.json>, ...],
//    "paths": [{"name": "aisle-3", "vehicle": "fork-agv", <path.json members>}, ...]}
struct LayoutDocument {
  struct Route {
    std::string name;
    std::string vehicle;
    PathDocument path;
  };
  std::vector<VehicleDocument> vehicles;
  std::vector<Route> routes;
};

absl::StatusOr<VehicleDocument> ParseVehicleJson(absl::string_view json,
                                                 absl::string_view source = "vehicle.json");
absl::StatusOr<PathDocument> ParsePathJson(absl::string_view json,
                                           absl::string_view source = "path.json");
absl::StatusOr<LayoutDocument> ParseLayoutJson(absl::string_view json,
                                               absl::string_view source = "layout.json");

// The same, from a value inside a larger document.
absl::StatusOr<VehicleDocument> ReadVehicleValue(const JsonValueRef& value);
absl::StatusOr<PathDocument> ReadPathValue(const JsonValueRef& value);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_EXCHANGE_JSON_H_
