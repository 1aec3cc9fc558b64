#include "services/floorplan/polyline.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <utility>

#include "Eigen/Eigenvalues"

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

std::vector<size_t> SimplifiedIndices(const Polyline& line, double tolerance) {
  const std::vector<Eigen::Vector2d>& p = line.points;
  std::vector<size_t> kept;
  if (p.size() < 3) {
    for (size_t i = 0; i < p.size(); ++i) kept.push_back(i);
    return kept;
  }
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
  for (size_t i = 0; i < p.size(); ++i) {
    if (keep[i]) kept.push_back(i);
  }
  return kept;
}

Polyline SimplifyPolyline(const Polyline& line, double tolerance) {
  Polyline out{.points = {}, .closed = line.closed};
  for (size_t i : SimplifiedIndices(line, tolerance)) out.points.push_back(line.points[i]);
  return out;
}

namespace {

// A line through `points` by least squares (its centroid and direction), if they span one.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> FitLine(
    const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 4) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) scatter += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  return std::make_pair(mean, solver.eigenvectors().col(1));
}

}  // namespace

Polyline SharpenCorners(const Polyline& line, double tolerance, double min_edge, double exclude,
                        double max_move) {
  const std::vector<Eigen::Vector2d>& p = line.points;
  const size_t n = p.size();
  const std::vector<size_t> corners = SimplifiedIndices(line, tolerance);
  const size_t m = corners.size();
  if (m < 3) return line;
  const size_t edges = line.closed ? m : m - 1;
  // Simplified edge e runs over refined vertices corners[e] .. end(e) (wrapping round).
  auto end = [&](size_t e) { return e + 1 < m ? corners[e + 1] : corners[0] + n; };
  auto length = [&](size_t e) { return (p[end(e) % n] - p[corners[e]]).norm(); };
  // The refined vertices of edge e away from its ends, and the first and last of them.
  auto fit_points = [&](size_t e, size_t* first, size_t* last) {
    std::vector<Eigen::Vector2d> out;
    *first = *last = 0;
    bool any = false;
    for (size_t k = corners[e]; k <= end(e); ++k) {
      const Eigen::Vector2d& q = p[k % n];
      if ((q - p[corners[e]]).norm() <= exclude || (q - p[end(e) % n]).norm() <= exclude) continue;
      if (!any) *first = k;
      any = true;
      *last = k;
      out.push_back(q);
    }
    return out;
  };
  struct Replacement {
    size_t from, to;  // refined vertices [from, to) give way to `at` (indices mod n)
    Eigen::Vector2d at;
  };
  std::vector<Replacement> replacements;
  // Each long edge with the next long one, across a chamfer of short edges (where (4.3) cut the
  // corner) no longer than max_move all told.
  for (size_t e = 0; e < edges; ++e) {
    if (length(e) < min_edge) continue;
    size_t next = e + 1;
    double chamfer = 0;
    while (next < e + edges && length(next % m) < min_edge) chamfer += length(next++ % m);
    if (next >= e + edges || (!line.closed && next >= edges) || chamfer > max_move) continue;
    size_t b_first, b_last, a_first, a_last;
    const std::vector<Eigen::Vector2d> before = fit_points(e, &b_first, &b_last);
    const std::vector<Eigen::Vector2d> after = fit_points(next % m, &a_first, &a_last);
    const auto l1 = FitLine(before), l2 = FitLine(after);
    if (!l1 || !l2) continue;
    const double cross = l1->second.x() * l2->second.y() - l1->second.y() * l2->second.x();
    if (std::abs(cross) < 0.5) continue;  // turns by less than 30°: no corner to restore
    const Eigen::Vector2d d = l2->first - l1->first;
    const Eigen::Vector2d at =
        l1->first + (d.x() * l2->second.y() - d.y() * l2->second.x()) / cross * l1->second;
    if ((at - p[end(e) % n]).norm() > max_move) continue;
    replacements.push_back({(b_last + 1) % n, a_first % n, at});
  }
  if (replacements.empty()) return line;
  std::vector<char> dropped(n, 0);
  std::vector<std::optional<Eigen::Vector2d>> inserted(n);
  for (const Replacement& r : replacements) {
    for (size_t k = r.from; k != r.to; k = (k + 1) % n) dropped[k] = 1;
    inserted[r.from] = r.at;
  }
  Polyline out{.points = {}, .closed = line.closed};
  for (size_t k = 0; k < n; ++k) {
    if (inserted[k]) out.points.push_back(*inserted[k]);
    if (!dropped[k]) out.points.push_back(p[k]);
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
