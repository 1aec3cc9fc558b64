#include "tools/simulate/footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scanforge::simulate {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

Polygon AxisRectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Polygon Rectangle(const Eigen::Vector2d& center, const Eigen::Vector2d& half_size, double yaw) {
  const Eigen::Rotation2Dd rotation(yaw);
  Polygon out;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1),
                                        Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1)}) {
    out.push_back(center + rotation * corner.cwiseProduct(half_size));
  }
  return out;
}

Polygon RegularPolygon(const Eigen::Vector2d& center, double radius, int sides) {
  Polygon out;
  for (int i = 0; i < sides; ++i) {
    const double angle = 2 * M_PI * i / sides;
    out.push_back(center + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return out;
}

bool ConvexContains(absl::Span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& p) {
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    if (Cross(b - a, p - a) < 0) return false;
  }
  return !polygon.empty();
}

double ConvexDistance(absl::Span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& p) {
  if (ConvexContains(polygon, p)) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best, SegmentDistance(polygon[i], polygon[(i + 1) % polygon.size()], p));
  }
  return best;
}

double InsetDepth(absl::Span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& p) {
  double depth = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - a;
    depth = std::min(depth, Cross(edge, p - a) / edge.norm());
  }
  return depth;
}

Eigen::AlignedBox2d Bounds(absl::Span<const Eigen::Vector2d> polygon) {
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& p : polygon) box.extend(p);
  return box;
}

bool Separated(absl::Span<const Eigen::Vector2d> a, absl::Span<const Eigen::Vector2d> b,
               double gap) {
  const auto separates = [gap](absl::Span<const Eigen::Vector2d> p,
                               absl::Span<const Eigen::Vector2d> q) {
    for (size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d edge = p[(i + 1) % p.size()] - p[i];
      // Outward normal of a counter-clockwise polygon's edge.
      const Eigen::Vector2d normal = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
      double nearest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& v : q) nearest = std::min(nearest, normal.dot(v - p[i]));
      if (nearest >= gap) return true;
    }
    return false;
  };
  return separates(a, b) || separates(b, a);
}

bool PlanIsClear(absl::Span<const Footprint> footprints, absl::Span<const Eigen::Vector2d> polygon,
                 double z0, double z1, double clearance) {
  const Eigen::AlignedBox2d box = Bounds(polygon);
  for (const Footprint& f : footprints) {
    if (f.z_max <= z0 || f.z_min >= z1) continue;
    const Eigen::AlignedBox2d other = Bounds(f.polygon);
    if (box.exteriorDistance(other) > clearance) continue;
    if (!Separated(polygon, f.polygon, clearance)) return false;
  }
  return true;
}

}  // namespace scanforge::simulate
