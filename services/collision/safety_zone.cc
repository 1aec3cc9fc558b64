#include "services/collision/safety_zone.h"

#include <cmath>
#include <numbers>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double SignedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    area += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return area / 2;
}

// The part of convex polygon `region` left of the directed line a -> b.
std::vector<Eigen::Vector2d> ClipLeftOf(const std::vector<Eigen::Vector2d>& region,
                                        const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  std::vector<Eigen::Vector2d> clipped;
  const Eigen::Vector2d d = b - a;
  for (size_t i = 0; i < region.size(); ++i) {
    const Eigen::Vector2d& p = region[i];
    const Eigen::Vector2d& q = region[(i + 1) % region.size()];
    const double sp = Cross(d, p - a), sq = Cross(d, q - a);
    if (sp >= 0) clipped.push_back(p);
    if ((sp >= 0) != (sq >= 0)) clipped.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return clipped;
}

// The kernel of a counter-clockwise polygon: the points that see all of it.
std::vector<Eigen::Vector2d> Kernel(const std::vector<Eigen::Vector2d>& polygon) {
  Eigen::Vector2d lo = polygon[0], hi = polygon[0];
  for (const Eigen::Vector2d& p : polygon) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<Eigen::Vector2d> region = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  for (size_t i = 0; i < polygon.size() && !region.empty(); ++i) {
    region = ClipLeftOf(region, polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return region;
}

}  // namespace

absl::StatusOr<SafetyZone> SafetyZone::Create(std::string name,
                                              std::vector<Eigen::Vector2d> polygon, double z_min,
                                              double z_max) {
  const auto error = [&](absl::string_view why) {
    return absl::InvalidArgumentError(absl::StrCat("safety zone '", name, "': ", why));
  };
  if (polygon.size() < 3) return error("its polygon needs at least 3 vertices");
  if (!(z_max >= z_min)) return error("z_max is below z_min");
  const double area = SignedArea(polygon);
  if (std::abs(area) < 1e-12) return error("its polygon has no area");
  if (area < 0) std::reverse(polygon.begin(), polygon.end());
  const std::vector<Eigen::Vector2d> kernel = Kernel(polygon);
  if (kernel.size() < 3 || SignedArea(kernel) < 1e-12) {
    return error("its polygon is not star-shaped (no point inside sees all its edges)");
  }
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& k : kernel) centre += k;
  centre /= static_cast<double>(kernel.size());
  // From a kernel point every edge turns the same way; a self-crossing polygon whose edges all
  // face one region still goes round it more than once.
  double turn = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d a = polygon[i] - centre, b = polygon[(i + 1) % polygon.size()] - centre;
    turn += std::atan2(Cross(a, b), a.dot(b));
  }
  if (std::abs(turn - 2 * std::numbers::pi) > 1e-6) {
    return error("its polygon is not star-shaped (it winds round its kernel more than once)");
  }

  SafetyZone zone;
  zone.name_ = std::move(name);
  zone.z_min_ = z_min;
  zone.z_max_ = z_max;
  zone.kernel_ = centre;
  std::vector<Eigen::Vector3d> corners;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const Eigen::Vector2d inward = Eigen::Vector2d(-(b - a).y(), (b - a).x()).normalized();
    zone.edge_normal_.push_back(inward);
    zone.edge_offset_.push_back(inward.dot(a));
    corners.emplace_back(a.x(), a.y(), z_min);
    corners.emplace_back(a.x(), a.y(), z_max);
  }
  zone.polygon_ = std::move(polygon);
  // Axis-aligned in the vehicle frame: the zone is a prism standing on its xy polygon.
  Eigen::Vector3d lo = corners[0], hi = corners[0];
  for (const Eigen::Vector3d& c : corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  zone.box_.center = (lo + hi) / 2;
  zone.box_.half = (hi - lo) / 2;
  return zone;
}

bool SafetyZone::Contains(const Eigen::Vector3d& p) const {
  if (p.z() < z_min_ - kBoundaryTolerance || p.z() > z_max_ + kBoundaryTolerance) return false;
  const Eigen::Vector2d q = p.head<2>() - kernel_;
  const size_t n = polygon_.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = polygon_[i] - kernel_, b = polygon_[(i + 1) % n] - kernel_;
    // The wedge from the kernel point between a and b (both rays included).
    if (Cross(a, q) < 0 || Cross(q, b) < 0) continue;
    return edge_normal_[i].dot(p.head<2>()) >= edge_offset_[i] - kBoundaryTolerance;
  }
  // Only q = 0 up to rounding falls through the wedges: the kernel point is inside.
  return true;
}

}  // namespace scanforge
