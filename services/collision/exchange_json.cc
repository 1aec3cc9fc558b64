#include "services/collision/exchange_json.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

absl::StatusOr<std::string> OptionalString(const JsonValueRef& object, absl::string_view key) {
  std::optional<JsonValueRef> field = object.OptionalField(key);
  if (!field.has_value() || field->IsNull()) return std::string();
  return field->String();
}

absl::StatusOr<std::vector<Eigen::Vector2d>> Points2(const JsonValueRef& value) {
  absl::StatusOr<std::vector<std::vector<double>>> tuples = value.NumberTuples(2);
  if (!tuples.ok()) return tuples.status();
  std::vector<Eigen::Vector2d> points;
  for (const std::vector<double>& t : *tuples) points.emplace_back(t[0], t[1]);
  return points;
}

absl::StatusOr<Eigen::Vector2d> Point2(const JsonValueRef& value) {
  absl::StatusOr<std::vector<double>> xy = value.Numbers(2);
  if (!xy.ok()) return xy.status();
  return Eigen::Vector2d((*xy)[0], (*xy)[1]);
}

absl::StatusOr<PartSpec> ReadPart(const JsonValueRef& value) {
  PartSpec part;
  absl::StatusOr<std::string> name = value.StringField("name");
  if (!name.ok()) return name.status();
  part.name = *name;
  absl::StatusOr<JsonValueRef> vertices = value.Field("vertices");
  if (!vertices.ok()) return vertices.status();
  absl::StatusOr<std::vector<std::vector<double>>> tuples = vertices->NumberTuples(3);
  if (!tuples.ok()) return tuples.status();
  for (const std::vector<double>& t : *tuples) part.vertices.emplace_back(t[0], t[1], t[2]);
  return part;
}

absl::StatusOr<SafetyZoneSpec> ReadZone(const JsonValueRef& value) {
  SafetyZoneSpec zone;
  absl::StatusOr<std::string> name = value.StringField("name");
  if (!name.ok()) return name.status();
  zone.name = *name;
  absl::StatusOr<JsonValueRef> polygon = value.Field("polygon");
  if (!polygon.ok()) return polygon.status();
  absl::StatusOr<std::vector<Eigen::Vector2d>> points = Points2(*polygon);
  if (!points.ok()) return points.status();
  zone.polygon = *std::move(points);
  for (auto [key, target] : {std::pair{"z_min", &zone.z_min}, std::pair{"z_max", &zone.z_max}}) {
    absl::StatusOr<double> number = value.NumberField(key);
    if (!number.ok()) return number.status();
    *target = *number;
  }
  return zone;
}

absl::StatusOr<PathSegmentSpec> ReadSegment(const JsonValueRef& value) {
  PathSegmentSpec segment;
  absl::StatusOr<JsonValueRef> type = value.Field("type");
  if (!type.ok()) return type.status();
  absl::StatusOr<std::string> type_name = type->String();
  if (!type_name.ok()) return type_name.status();
  if (*type_name == "line") {
    segment.type = PathSegmentSpec::Type::kLine;
    for (const char* key : {"from", "to"}) {
      absl::StatusOr<JsonValueRef> field = value.Field(key);
      if (!field.ok()) return field.status();
      absl::StatusOr<Eigen::Vector2d> point = Point2(*field);
      if (!point.ok()) return point.status();
      segment.points.push_back(*point);
    }
  } else if (*type_name == "curve") {
    segment.type = PathSegmentSpec::Type::kCurve;
    absl::StatusOr<JsonValueRef> points = value.Field("points");
    if (!points.ok()) return points.status();
    absl::StatusOr<std::vector<Eigen::Vector2d>> samples = Points2(*points);
    if (!samples.ok()) return samples.status();
    if (samples->size() < 2) return points->Error("a curve needs at least 2 points");
    segment.points = *std::move(samples);
  } else {
    return type->Error(absl::StrCat("expected \"line\" or \"curve\", got \"", *type_name, "\""));
  }
  absl::StatusOr<std::string> zone = OptionalString(value, "safety_zone");
  if (!zone.ok()) return zone.status();
  segment.safety_zone = *zone;
  absl::StatusOr<std::string> direction = OptionalString(value, "direction");
  if (!direction.ok()) return direction.status();
  if (*direction == "backward") {
    segment.direction = TravelDirection::kBackward;
  } else if (!direction->empty() && *direction != "forward") {
    return value.OptionalField("direction")
        ->Error(absl::StrCat("expected \"forward\" or \"backward\", got \"", *direction, "\""));
  }
  return segment;
}

}  // namespace

absl::StatusOr<VehicleDocument> ReadVehicleValue(const JsonValueRef& value) {
  VehicleDocument vehicle;
  absl::StatusOr<std::string> name = value.StringField("name");
  if (!name.ok()) return name.status();
  vehicle.name = *name;
  absl::StatusOr<std::string> mesh = OptionalString(value, "mesh");
  if (!mesh.ok()) return mesh.status();
  vehicle.mesh = *mesh;
  if (std::optional<JsonValueRef> parts = value.OptionalField("parts")) {
    absl::StatusOr<std::vector<JsonValueRef>> elements = parts->Array();
    if (!elements.ok()) return elements.status();
    for (const JsonValueRef& element : *elements) {
      absl::StatusOr<PartSpec> part = ReadPart(element);
      if (!part.ok()) return part.status();
      vehicle.parts.push_back(*std::move(part));
    }
  }
  if (vehicle.parts.empty() == vehicle.mesh.empty()) {
    return value.Error("give either \"parts\" or \"mesh\"");
  }
  if (std::optional<JsonValueRef> zones = value.OptionalField("safety_zones")) {
    absl::StatusOr<std::vector<JsonValueRef>> elements = zones->Array();
    if (!elements.ok()) return elements.status();
    for (const JsonValueRef& element : *elements) {
      absl::StatusOr<SafetyZoneSpec> zone = ReadZone(element);
      if (!zone.ok()) return zone.status();
      vehicle.zones.push_back(*std::move(zone));
    }
  }
  return vehicle;
}

absl::StatusOr<PathDocument> ReadPathValue(const JsonValueRef& value) {
  PathDocument path;
  if (std::optional<JsonValueRef> step = value.OptionalField("step")) {
    absl::StatusOr<double> number = step->Number();
    if (!number.ok()) return number.status();
    if (!(*number > 0) || !std::isfinite(*number)) return step->Error("expected a step > 0");
    path.step = *number;
  }
  absl::StatusOr<JsonValueRef> segments = value.Field("segments");
  if (!segments.ok()) return segments.status();
  absl::StatusOr<std::vector<JsonValueRef>> elements = segments->Array();
  if (!elements.ok()) return elements.status();
  if (elements->empty()) return segments->Error("a path needs at least one segment");
  for (const JsonValueRef& element : *elements) {
    absl::StatusOr<PathSegmentSpec> segment = ReadSegment(element);
    if (!segment.ok()) return segment.status();
    path.segments.push_back(*std::move(segment));
  }
  return path;
}

absl::StatusOr<VehicleDocument> ParseVehicleJson(absl::string_view json, absl::string_view source) {
  absl::StatusOr<google::protobuf::Value> value = JsonValueRef::Parse(json, source);
  if (!value.ok()) return value.status();
  return ReadVehicleValue(JsonValueRef(*value, std::string(source)));
}

absl::StatusOr<PathDocument> ParsePathJson(absl::string_view json, absl::string_view source) {
  absl::StatusOr<google::protobuf::Value> value = JsonValueRef::Parse(json, source);
  if (!value.ok()) return value.status();
  return ReadPathValue(JsonValueRef(*value, std::string(source)));
}

absl::StatusOr<LayoutDocument> ParseLayoutJson(absl::string_view json, absl::string_view source) {
  absl::StatusOr<google::protobuf::Value> parsed = JsonValueRef::Parse(json, source);
  if (!parsed.ok()) return parsed.status();
  const JsonValueRef root(*parsed, std::string(source));
  LayoutDocument layout;
  absl::StatusOr<JsonValueRef> vehicles = root.Field("vehicles");
  if (!vehicles.ok()) return vehicles.status();
  absl::StatusOr<std::vector<JsonValueRef>> vehicle_values = vehicles->Array();
  if (!vehicle_values.ok()) return vehicle_values.status();
  for (const JsonValueRef& value : *vehicle_values) {
    absl::StatusOr<VehicleDocument> vehicle = ReadVehicleValue(value);
    if (!vehicle.ok()) return vehicle.status();
    layout.vehicles.push_back(*std::move(vehicle));
  }
  absl::StatusOr<JsonValueRef> paths = root.Field("paths");
  if (!paths.ok()) return paths.status();
  absl::StatusOr<std::vector<JsonValueRef>> path_values = paths->Array();
  if (!path_values.ok()) return path_values.status();
  for (const JsonValueRef& value : *path_values) {
    LayoutDocument::Route route;
    for (auto [key, target] :
         {std::pair{"name", &route.name}, std::pair{"vehicle", &route.vehicle}}) {
      absl::StatusOr<std::string> text = value.StringField(key);
      if (!text.ok()) return text.status();
      *target = *text;
    }
    absl::StatusOr<PathDocument> path = ReadPathValue(value);
    if (!path.ok()) return path.status();
    route.path = *std::move(path);
    layout.routes.push_back(std::move(route));
  }
  return layout;
}

}  // namespace scanforge
