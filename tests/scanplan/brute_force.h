#ifndef SCANFORGE_TESTS_SCANPLAN_BRUTE_FORCE_H_
#define SCANFORGE_TESTS_SCANPLAN_BRUTE_FORCE_H_

// The equations of thesis §6.2 evaluated the slow, literal way, cell by cell and segment by
// segment, independently of the library's sweep, tables and runs: what the planner's figures are
// checked against.
#include <algorithm>
#include <cmath>
#include <vector>

#include "services/scanplan/floor_plan.h"
#include "services/scanplan/plan_grid.h"
#include "services/scanplan/scanplan_options.h"

namespace scanforge::brute {

inline double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// (6.6), with ρ the horizontal distance.
inline double F(double rho, const ScanplanOptions& o) {
  const double d = o.cell, h = o.scanner_height;
  return (std::atan((2 * rho + d) / (2 * h)) - std::atan((2 * rho - d) / (2 * h))) /
         (o.resolution_mrad * 1e-3);
}

// W^γ = 0 (6.7): p in the three half planes of γ = (a, b) seen from o.
inline bool Occludes(const PlanSegment& s, const Eigen::Vector2d& o, const Eigen::Vector2d& p) {
  const Eigen::Vector2d a = s.a, b = s.b;
  if (std::abs(Cross(a - o, b - o)) < 1e-12) return false;  // aligned: the special case
  const bool beyond = Cross(b - a, o - a) * Cross(b - a, p - a) < 0;
  const bool past_a = Cross(a - o, p - o) * Cross(a - o, b - o) > 0;
  const bool past_b = Cross(b - o, p - o) * Cross(b - o, a - o) > 0;
  return beyond && past_a && past_b;
}

// Whether segment s touches the closed square of side d at lower-left corner (x0, y0).
inline bool TouchesSquare(const PlanSegment& s, double x0, double y0, double d) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d e = s.b - s.a;
  const double p[4] = {-e.x(), e.x(), -e.y(), e.y()};
  const double q[4] = {s.a.x() - x0, x0 + d - s.a.x(), s.a.y() - y0, y0 + d - s.a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
    } else {
      const double r = q[i] / p[i];
      if (p[i] < 0)
        t0 = std::max(t0, r);
      else
        t1 = std::min(t1, r);
    }
  }
  return t0 <= t1;
}

// c (6.4) of the floor cell `cell` from a station standing at `station`'s centre, with the
// visibility (6.11) W A^H A^V D evaluated against every segment of `plan`.
inline double C(const PlanGrid& g, const FloorPlan& plan, const ScanplanOptions& o, int64_t station,
                int64_t cell) {
  if (!g.Is(cell, kFloorCell)) return 0;
  const Eigen::Vector2d so = g.Center(station), p = g.Center(cell);
  const double rho = (p - so).norm();
  const double h = o.scanner_height;
  const double beta = std::atan(rho / h) * 180 / M_PI;  // (6.9)
  if (!(o.min_incidence_deg < beta && beta < o.max_incidence_deg)) return 0;
  const double range = std::sqrt(rho * rho + h * h);  // (6.10)
  if (!(o.min_range < range && range < o.max_range)) return 0;
  for (const PlanSegment& s : plan.segments) {
    if (Occludes(s, so, p)) return 0;
  }
  // (6.8) on cells a segment crosses: the crossing segment whose line runs nearest the centre.
  const double x0 = g.frame.origin_x + g.Col(cell) * o.cell,
               y0 = g.frame.origin_y + g.Row(cell) * o.cell;
  double nearest = 1e300;
  const PlanSegment* through = nullptr;
  for (const PlanSegment& s : plan.segments) {
    if (!TouchesSquare(s, x0, y0, o.cell)) continue;
    const Eigen::Vector2d e = (s.b - s.a).normalized();
    const double d = std::abs(Cross(e, p - s.a));
    if (d < nearest) {
      nearest = d;
      through = &s;
    }
  }
  if (through != nullptr) {
    const Eigen::Vector2d e = (through->b - through->a).normalized();
    const Eigen::Vector2d beam = (p - so).normalized();
    const double alpha = std::acos(std::min(1.0, std::abs(Cross(e, beam)))) * 180 / M_PI;
    if (alpha > o.max_incidence_deg) return 0;
  }
  return std::min(F(rho, o), o.TargetLines());
}

// Σ c per cell of a sequence of stations (cells), uncapped.
inline std::vector<double> Sums(const PlanGrid& g, const FloorPlan& plan, const ScanplanOptions& o,
                                const std::vector<int64_t>& stations) {
  std::vector<double> sums(static_cast<size_t>(g.frame.cells()), 0);
  for (int64_t s : stations) {
    for (int64_t c = 0; c < g.frame.cells(); ++c) sums[c] += C(g, plan, o, s, c);
  }
  return sums;
}

// (6.3) of the station at position t of the sequence.
inline double Overlap(const PlanGrid& g, const FloorPlan& plan, const ScanplanOptions& o,
                      const std::vector<int64_t>& stations, size_t t) {
  double num = 0, den = 0;
  for (int64_t c = 0; c < g.frame.cells(); ++c) {
    const double ct = C(g, plan, o, stations[t], c);
    if (ct == 0) continue;
    double before = 0;
    for (size_t v = 0; v < t; ++v) before += C(g, plan, o, stations[v], c);
    num += std::min(before, ct);
    den += ct;
  }
  return den > 0 ? num / den : 0;
}

}  // namespace scanforge::brute

#endif  // SCANFORGE_TESTS_SCANPLAN_BRUTE_FORCE_H_
