// The plan.json side of plan_reader.h, on protobuf's JSON parser (google.protobuf.Value), as the
// other JSON inputs of the repository.
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include "absl/strings/str_cat.h"
#include "services/scanplan/plan_reader.h"

namespace scanforge {
namespace {

using google::protobuf::ListValue;
using google::protobuf::Value;

absl::Status Invalid(absl::string_view where, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat("plan.json: ", where, ": ", what));
}

absl::StatusOr<Eigen::Vector2d> Point(const Value& value, const std::string& where) {
  if (!value.has_list_value() || value.list_value().values_size() != 2 ||
      !value.list_value().values(0).has_number_value() ||
      !value.list_value().values(1).has_number_value()) {
    return Invalid(where, "expected [x, y]");
  }
  return Eigen::Vector2d(value.list_value().values(0).number_value(),
                         value.list_value().values(1).number_value());
}

absl::StatusOr<Polygon2d> Points(const Value& value, const std::string& where) {
  if (!value.has_list_value()) return Invalid(where, "expected [[x, y], ...]");
  Polygon2d points;
  for (int i = 0; i < value.list_value().values_size(); ++i) {
    absl::StatusOr<Eigen::Vector2d> p =
        Point(value.list_value().values(i), absl::StrCat(where, "[", i, "]"));
    if (!p.ok()) return p.status();
    points.push_back(*p);
  }
  return points;
}

const Value* Field(const Value& root, const char* name) {
  const auto& fields = root.struct_value().fields();
  const auto it = fields.find(name);
  return it == fields.end() ? nullptr : &it->second;
}

}  // namespace

absl::StatusOr<FloorPlan> ParsePlanJson(absl::string_view text) {
  Value root;
  if (!google::protobuf::util::JsonStringToMessage(std::string(text), &root).ok() ||
      !root.has_struct_value()) {
    return absl::InvalidArgumentError("plan.json: not a JSON object");
  }
  FloorPlan plan;
  plan.format = "json";
  const Value* segments = Field(root, "segments");
  if (segments == nullptr || !segments->has_list_value()) {
    return Invalid("segments", "required: [[[x0, y0], [x1, y1]], ...]");
  }
  for (int i = 0; i < segments->list_value().values_size(); ++i) {
    const std::string where = absl::StrCat("segments[", i, "]");
    absl::StatusOr<Polygon2d> ends = Points(segments->list_value().values(i), where);
    if (!ends.ok()) return ends.status();
    if (ends->size() != 2) return Invalid(where, "expected [[x0, y0], [x1, y1]]");
    plan.segments.push_back({(*ends)[0], (*ends)[1]});
  }
  if (const Value* floor = Field(root, "floor"); floor != nullptr) {
    absl::StatusOr<Polygon2d> outline = Points(*floor, "floor");
    if (!outline.ok()) return outline.status();
    plan.floor = *std::move(outline);
    if (plan.floor.empty()) return Invalid("floor", "empty outline");
  }
  if (const Value* solids = Field(root, "solids"); solids != nullptr) {
    if (!solids->has_list_value()) return Invalid("solids", "expected [[[x, y], ...], ...]");
    for (int i = 0; i < solids->list_value().values_size(); ++i) {
      absl::StatusOr<Polygon2d> solid =
          Points(solids->list_value().values(i), absl::StrCat("solids[", i, "]"));
      if (!solid.ok()) return solid.status();
      for (size_t e = 0; e < solid->size(); ++e) {
        plan.segments.push_back({(*solid)[e], (*solid)[(e + 1) % solid->size()]});
      }
      plan.solids.push_back(*std::move(solid));
    }
  }
  if (absl::Status s = FinishPlan(plan, "plan.json"); !s.ok()) return s;
  return plan;
}

}  // namespace scanforge
