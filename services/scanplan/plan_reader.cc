#include "services/scanplan/plan_reader.h"

#include <cmath>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

bool Finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

double Area(const Polygon2d& polygon) {
  double twice = 0;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    twice += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
  }
  return 0.5 * twice;
}

}  // namespace

absl::Status FinishPlan(FloorPlan& plan, absl::string_view source) {
  std::vector<PlanSegment> kept;
  kept.reserve(plan.segments.size());
  for (const PlanSegment& s : plan.segments) {
    if (!Finite(s.a) || !Finite(s.b)) {
      return absl::InvalidArgumentError(absl::StrCat(source, ": a coordinate is not finite"));
    }
    if ((s.b - s.a).norm() > 1e-9) kept.push_back(s);
  }
  plan.segments = std::move(kept);
  if (plan.segments.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(source,
                     ": no usable segment (a plan needs walls: LINE, LWPOLYLINE, "
                     "POLYLINE, CIRCLE or ARC entities, or \"segments\")"));
  }
  if (!plan.floor.empty()) {
    if (plan.floor.size() > 1 && (plan.floor.front() - plan.floor.back()).norm() < 1e-9) {
      plan.floor.pop_back();
    }
    for (const Eigen::Vector2d& p : plan.floor) {
      if (!Finite(p))
        return absl::InvalidArgumentError(absl::StrCat(source, ": floor: not finite"));
    }
    if (plan.floor.size() < 3 || std::abs(Area(plan.floor)) < 1e-9) {
      return absl::InvalidArgumentError(absl::StrCat(
          source, ": floor: the outline needs at least 3 points enclosing an area, got ",
          plan.floor.size(), " points"));
    }
  }
  for (size_t i = 0; i < plan.solids.size(); ++i) {
    if (plan.solids[i].size() < 3 || std::abs(Area(plan.solids[i])) < 1e-12) {
      return absl::InvalidArgumentError(
          absl::StrCat(source, ": solid ", i + 1, " encloses no area (fewer than 3 points?)"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<FloorPlan> ReadPlan(absl::string_view name, absl::string_view bytes,
                                   absl::string_view layer) {
  const std::string lower = absl::AsciiStrToLower(name);
  if (absl::EndsWith(lower, ".dxf")) return ReadPlanDxf(bytes, layer);
  if (absl::EndsWith(lower, ".json")) return ParsePlanJson(bytes);
  const absl::string_view content = absl::StripLeadingAsciiWhitespace(bytes);
  if (absl::StartsWith(content, "{")) return ParsePlanJson(bytes);
  return ReadPlanDxf(bytes, layer);
}

}  // namespace scanforge
