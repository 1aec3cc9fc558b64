#include "services/floorplan/polyline.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace scanforge {
namespace {

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Marks the vertices of points[first..last] Douglas–Peucker keeps; iterative, as contours of a
// large building have millions of vertices.
void MarkKept(const std::vector<Eigen::Vector2d>& points, size_t first, size_t last,
              double tolerance, std::vector<char>& keep) {
  std::vector<std::pair<size_t, size_t>> stack = {{first, last}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = -1;
    size_t index = a;
    for (size_t i = a + 1; i < b; ++i) {
      const double d = SegmentDistance(points[i], points[a], points[b]);
      if (d > worst) {
        worst = d;
        index = i;
      }
    }
    if (worst > tolerance) {
      keep[index] = 1;
      stack.emplace_back(a, index);
      stack.emplace_back(index, b);
    }
  }
}

}  // namespace

Polyline SimplifyPolyline(const Polyline& line, double tolerance) {
  const std::vector<Eigen::Vector2d>& p = line.points;
  if (p.size() < 3) return line;
  std::vector<Eigen::Vector2d> points = p;
  size_t split = points.size() - 1;
  if (line.closed) {
    double far = -1;
    for (size_t i = 1; i < p.size(); ++i) {
      const double d = (p[i] - p[0]).squaredNorm();
      if (d > far) {
        far = d;
        split = i;
      }
    }
    points.push_back(p[0]);  // walk the ring back to its start
  }
  std::vector<char> keep(points.size(), 0);
  keep.front() = keep.back() = 1;
  keep[split] = 1;
  MarkKept(points, 0, split, tolerance, keep);
  MarkKept(points, split, points.size() - 1, tolerance, keep);
  Polyline out{.points = {}, .closed = line.closed};
  for (size_t i = 0; i < p.size(); ++i) {
    if (keep[i]) out.points.push_back(p[i]);
  }
  return out;
}

double MaxDeviation(const Polyline& dense, const Polyline& coarse) {
  const std::vector<Eigen::Vector2d>& c = coarse.points;
  if (c.empty()) return std::numeric_limits<double>::infinity();
  const size_t edges = coarse.closed ? c.size() : c.size() - 1;
  double worst = 0;
  for (const Eigen::Vector2d& p : dense.points) {
    double best = edges == 0 ? (p - c[0]).norm() : std::numeric_limits<double>::infinity();
    for (size_t e = 0; e < edges; ++e) {
      best = std::min(best, SegmentDistance(p, c[e], c[(e + 1) % c.size()]));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace scanforge
