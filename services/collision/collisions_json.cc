#include "services/collision/collisions_json.h"

#include "common/util/json_value.h"

namespace scanforge {
namespace {

using google::protobuf::Struct;
using google::protobuf::Value;

Value Vector(const Eigen::Vector3d& v) { return JsonNumbers({v.x(), v.y(), v.z()}); }

Value Optional(const std::optional<double>& number) {
  return number.has_value() ? JsonNumber(*number) : JsonNull();
}

void Set(Value& object, const char* key, Value value) {
  (*object.mutable_struct_value()->mutable_fields())[key] = std::move(value);
}

}  // namespace

absl::string_view EventKindName(CollisionEvent::Kind kind) {
  switch (kind) {
    case CollisionEvent::Kind::kSafetyZone:
      return "safety_zone";
    case CollisionEvent::Kind::kPartObb:
      return "part_obb";
    case CollisionEvent::Kind::kPart:
      return "part";
  }
  return "part";
}

std::string CollisionsJson(const Vehicle& vehicle, const PathCheck& check) {
  Value root;
  Value poses, events;
  poses.mutable_list_value();
  events.mutable_list_value();
  for (size_t i = 0; i < check.poses.size(); ++i) {
    const VehiclePose& pose = check.poses[i];
    Value p;
    Set(p, "index", JsonNumber(static_cast<double>(i)));
    Set(p, "segment", JsonNumber(pose.segment));
    Set(p, "s", JsonNumber(pose.s));
    Set(p, "position", Vector(pose.position));
    Value rotation;
    for (int row = 0; row < 3; ++row) {
      *rotation.mutable_list_value()->add_values() = Vector(pose.rotation.row(row).transpose());
    }
    Set(p, "rotation", std::move(rotation));
    Set(p, "clearance", Optional(check.results[i].clearance));
    *poses.mutable_list_value()->add_values() = std::move(p);
    for (const CollisionEvent& event : check.results[i].events) {
      Value e;
      Set(e, "pose", JsonNumber(static_cast<double>(i)));
      Set(e, "kind", JsonString(EventKindName(event.kind)));
      if (event.kind == CollisionEvent::Kind::kSafetyZone) {
        Set(e, "zone", JsonString(vehicle.zones[event.index].name()));
      } else {
        Set(e, "part", JsonString(vehicle.parts[event.index].name));
      }
      Set(e, "point", Vector(event.point));
      *events.mutable_list_value()->add_values() = std::move(e);
    }
  }
  Value summary;
  Set(summary, "poses", JsonNumber(static_cast<double>(check.summary.poses)));
  Set(summary, "poses_in_collision",
      JsonNumber(static_cast<double>(check.summary.poses_in_collision)));
  Set(summary, "first_collision_s", Optional(check.summary.first_collision_s));
  Set(root, "poses", std::move(poses));
  Set(root, "events", std::move(events));
  Set(root, "summary", std::move(summary));
  return JsonValueToString(root) + "\n";
}

}  // namespace scanforge
