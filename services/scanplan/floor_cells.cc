// BuildPlanGrid: Γ by exact segment-square intersection, the solids and the explicit floor by
// cell centres, the enclosed floor by flood fills over the cells no segment crosses.
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "absl/strings/str_cat.h"
#include "services/scanplan/plan_grid.h"

namespace scanforge {
namespace {

// Beyond this the per-cell arrays (a few bytes a cell) outgrow a worker.
constexpr int64_t kMaxCells = int64_t{400} << 20;

// Calls mark(col, row) for every cell whose closed square the segment touches: per row band, the
// segment clipped to the band gives a range of columns.
template <typename Mark>
void ForEachCrossedCell(const GridFrame& f, const PlanSegment& s, Mark&& mark) {
  const double d = f.resolution;
  const double ax = (s.a.x() - f.origin_x) / d, ay = (s.a.y() - f.origin_y) / d;
  const double bx = (s.b.x() - f.origin_x) / d, by = (s.b.y() - f.origin_y) / d;
  const int row0 = std::max(0, static_cast<int>(std::floor(std::min(ay, by))));
  const int row1 = std::min(f.height - 1, static_cast<int>(std::floor(std::max(ay, by))));
  for (int row = row0; row <= row1; ++row) {
    double t0 = 0, t1 = 1;
    if (by != ay) {
      const double ta = (row - ay) / (by - ay), tb = (row + 1 - ay) / (by - ay);
      t0 = std::max(0.0, std::min(ta, tb));
      t1 = std::min(1.0, std::max(ta, tb));
      if (t0 > t1) continue;
    }
    const double x0 = ax + t0 * (bx - ax), x1 = ax + t1 * (bx - ax);
    const int col0 = std::max(0, static_cast<int>(std::floor(std::min(x0, x1))));
    const int col1 = std::min(f.width - 1, static_cast<int>(std::floor(std::max(x0, x1))));
    for (int col = col0; col <= col1; ++col) mark(col, row);
  }
}

// Calls mark(col, row) for every cell whose centre lies inside `polygon` (even-odd).
template <typename Mark>
void ForEachCellInside(const GridFrame& f, const Polygon2d& polygon, Mark&& mark) {
  double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
  for (const Eigen::Vector2d& p : polygon) {
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  const int row0 = std::max(0, f.RowOf(y_min));
  const int row1 = std::min(f.height - 1, f.RowOf(y_max));
  std::vector<double> xs;
  for (int row = row0; row <= row1; ++row) {
    const double y = f.CenterY(row);
    xs.clear();
    for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
      const Eigen::Vector2d& u = polygon[i];
      const Eigen::Vector2d& v = polygon[j];
      if ((u.y() > y) != (v.y() > y)) {
        xs.push_back(u.x() + (y - u.y()) * (v.x() - u.x()) / (v.y() - u.y()));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Centres strictly between the crossings, as InsidePolygon decides them.
      const int col0 =
          std::max(0, static_cast<int>(std::floor((xs[k] - f.origin_x) / f.resolution + 0.5)));
      const int col1 =
          std::min(f.width - 1,
                   static_cast<int>(std::ceil((xs[k + 1] - f.origin_x) / f.resolution - 0.5)) - 1);
      for (int col = col0; col <= col1; ++col) {
        if (f.CenterX(col) > xs[k] && f.CenterX(col) < xs[k + 1]) mark(col, row);
      }
    }
  }
}

// Labels the 4-connected cells for which `open(cell)` holds from `seeds`, with `label`.
template <typename Open>
int64_t Flood(const PlanGrid& g, std::vector<int32_t>& labels, const std::vector<int64_t>& seeds,
              int32_t label, Open&& open) {
  std::deque<int64_t> queue;
  int64_t count = 0;
  for (int64_t s : seeds) {
    if (labels[s] == 0 && open(s)) {
      labels[s] = label;
      queue.push_back(s);
    }
  }
  const int w = g.frame.width, h = g.frame.height;
  while (!queue.empty()) {
    const int64_t c = queue.front();
    queue.pop_front();
    ++count;
    const int col = g.Col(c), row = g.Row(c);
    const int64_t next[4] = {col > 0 ? c - 1 : -1, col + 1 < w ? c + 1 : -1, row > 0 ? c - w : -1,
                             row + 1 < h ? c + w : -1};
    for (int64_t n : next) {
      if (n >= 0 && labels[n] == 0 && open(n)) {
        labels[n] = label;
        queue.push_back(n);
      }
    }
  }
  return count;
}

// The plan's segments cut where two of them cross, so that along any angular interval between
// segment ends the order of the segments by distance from a station does not change (the
// visibility sweep relies on it).
std::vector<PlanSegment> SplitAtCrossings(const GridFrame& frame,
                                          const std::vector<PlanSegment>& segments) {
  const SegmentBuckets buckets(frame, segments, 16, 0);
  std::vector<std::vector<double>> cuts(segments.size());
  std::vector<int32_t> near;
  for (size_t i = 0; i < segments.size(); ++i) {
    const PlanSegment& s = segments[i];
    buckets.Query(std::min(s.a.x(), s.b.x()), std::min(s.a.y(), s.b.y()),
                  std::max(s.a.x(), s.b.x()), std::max(s.a.y(), s.b.y()), near);
    const Eigen::Vector2d e = s.b - s.a;
    for (int32_t j : near) {
      if (j <= static_cast<int32_t>(i)) continue;
      const PlanSegment& t = segments[j];
      const Eigen::Vector2d f = t.b - t.a;
      const double den = e.x() * f.y() - e.y() * f.x();
      if (std::abs(den) < 1e-12 * e.norm() * f.norm()) continue;  // parallel
      const Eigen::Vector2d w = t.a - s.a;
      const double u = (w.x() * f.y() - w.y() * f.x()) / den;
      const double v = (w.x() * e.y() - w.y() * e.x()) / den;
      constexpr double kInside = 1e-9;
      if (u > kInside && u < 1 - kInside && v > kInside && v < 1 - kInside) {
        cuts[i].push_back(u);
        cuts[j].push_back(v);
      }
    }
  }
  std::vector<PlanSegment> out;
  for (size_t i = 0; i < segments.size(); ++i) {
    std::vector<double>& c = cuts[i];
    std::sort(c.begin(), c.end());
    Eigen::Vector2d from = segments[i].a;
    for (double u : c) {
      const Eigen::Vector2d to = segments[i].a + u * (segments[i].b - segments[i].a);
      out.push_back({from, to});
      from = to;
    }
    out.push_back({from, segments[i].b});
  }
  return out;
}

}  // namespace

double DistanceToSegment(const PlanSegment& s, const Eigen::Vector2d& p) {
  const Eigen::Vector2d e = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (s.a + t * e - p).norm();
}

SegmentBuckets::SegmentBuckets(const GridFrame& frame, const std::vector<PlanSegment>& segments,
                               int bucket_cells, double margin)
    : frame_(frame),
      bucket_cells_(bucket_cells),
      width_((frame.width + bucket_cells - 1) / bucket_cells),
      height_((frame.height + bucket_cells - 1) / bucket_cells),
      buckets_(static_cast<size_t>(width_) * height_) {
  const double size = bucket_cells * frame.resolution;
  for (size_t i = 0; i < segments.size(); ++i) {
    const PlanSegment& s = segments[i];
    const auto bucket = [&](double v, double origin, int n) {
      return std::clamp(static_cast<int>(std::floor((v - origin) / size)), 0, n - 1);
    };
    const int bx0 = bucket(std::min(s.a.x(), s.b.x()) - margin, frame.origin_x, width_);
    const int bx1 = bucket(std::max(s.a.x(), s.b.x()) + margin, frame.origin_x, width_);
    const int by0 = bucket(std::min(s.a.y(), s.b.y()) - margin, frame.origin_y, height_);
    const int by1 = bucket(std::max(s.a.y(), s.b.y()) + margin, frame.origin_y, height_);
    for (int by = by0; by <= by1; ++by) {
      for (int bx = bx0; bx <= bx1; ++bx) {
        buckets_[static_cast<size_t>(by) * width_ + bx].push_back(static_cast<int32_t>(i));
      }
    }
  }
}

const std::vector<int32_t>& SegmentBuckets::At(double x, double y) const {
  const double size = bucket_cells_ * frame_.resolution;
  const int bx =
      std::clamp(static_cast<int>(std::floor((x - frame_.origin_x) / size)), 0, width_ - 1);
  const int by =
      std::clamp(static_cast<int>(std::floor((y - frame_.origin_y) / size)), 0, height_ - 1);
  return buckets_[static_cast<size_t>(by) * width_ + bx];
}

void SegmentBuckets::Query(double x0, double y0, double x1, double y1,
                           std::vector<int32_t>& out) const {
  out.clear();
  const double size = bucket_cells_ * frame_.resolution;
  const auto bucket = [&](double v, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / size)), 0, n - 1);
  };
  for (int by = bucket(y0, frame_.origin_y, height_); by <= bucket(y1, frame_.origin_y, height_);
       ++by) {
    for (int bx = bucket(x0, frame_.origin_x, width_); bx <= bucket(x1, frame_.origin_x, width_);
         ++bx) {
      const std::vector<int32_t>& b = buckets_[static_cast<size_t>(by) * width_ + bx];
      out.insert(out.end(), b.begin(), b.end());
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

absl::StatusOr<PlanGrid> BuildPlanGrid(const FloorPlan& plan, double cell) {
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min;
  double x_max = -x_min, y_max = -x_min;
  const auto extend = [&](const Eigen::Vector2d& p) {
    x_min = std::min(x_min, p.x());
    x_max = std::max(x_max, p.x());
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  };
  for (const PlanSegment& s : plan.segments) {
    extend(s.a);
    extend(s.b);
  }
  for (const Eigen::Vector2d& p : plan.floor) extend(p);

  PlanGrid g;
  GridFrame& f = g.frame;
  f.resolution = cell;
  // Two cells of margin, and an origin on a multiple of δ, so that walls on round coordinates
  // lie on cell edges and never through a cell centre.
  f.origin_x = (std::floor(x_min / cell) - 2) * cell;
  f.origin_y = (std::floor(y_min / cell) - 2) * cell;
  const double w = std::ceil((x_max - f.origin_x) / cell) + 3;
  const double h = std::ceil((y_max - f.origin_y) / cell) + 3;
  if (w * h > static_cast<double>(kMaxCells)) {
    return absl::InvalidArgumentError(absl::StrCat("cell: a ", x_max - x_min, " x ", y_max - y_min,
                                                   " m plan at ", cell, " m makes ", w * h,
                                                   " cells, more than ", kMaxCells));
  }
  f.width = static_cast<int>(w);
  f.height = static_cast<int>(h);
  const size_t n = static_cast<size_t>(f.cells());
  g.segments = SplitAtCrossings(f, plan.segments);
  g.flags.assign(n, 0);
  g.cell_segment.assign(n, -1);
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < g.segments.size(); ++i) {
    const PlanSegment& s = g.segments[i];
    const Eigen::Vector2d e = (s.b - s.a).normalized();
    ForEachCrossedCell(f, s, [&](int col, int row) {
      const int64_t c = g.Index(col, row);
      g.flags[c] |= kSegmentCell;
      const Eigen::Vector2d centre(f.CenterX(col), f.CenterY(row));
      const double line_distance =
          std::abs((centre - s.a).x() * e.y() - (centre - s.a).y() * e.x());
      if (line_distance < nearest[c]) {
        nearest[c] = line_distance;
        g.cell_segment[c] = static_cast<int32_t>(i);
      }
    });
  }
  for (const Polygon2d& solid : plan.solids) {
    ForEachCellInside(f, solid,
                      [&](int col, int row) { g.flags[g.Index(col, row)] |= kSolidCell; });
  }

  if (!plan.floor.empty()) {
    ForEachCellInside(f, plan.floor, [&](int col, int row) {
      const int64_t c = g.Index(col, row);
      if (!g.Is(c, kSolidCell)) g.flags[c] |= kFloorCell;
    });
  } else {
    // Outside: what a fill from the border reaches between the segments; then the largest
    // walled-in region is the floor, and the others are pockets nobody can walk into.
    std::vector<int32_t> labels(n, 0);
    std::vector<int64_t> border;
    for (int col = 0; col < f.width; ++col) {
      border.push_back(g.Index(col, 0));
      border.push_back(g.Index(col, f.height - 1));
    }
    for (int row = 0; row < f.height; ++row) {
      border.push_back(g.Index(0, row));
      border.push_back(g.Index(f.width - 1, row));
    }
    const auto open = [&](int64_t c) { return !g.Is(c, kSegmentCell | kSolidCell); };
    Flood(g, labels, border, -1, open);
    int32_t next_label = 1, best_label = 0;
    int64_t best_size = 0, enclosed = 0;
    for (size_t c = 0; c < n; ++c) {
      if (labels[c] != 0 || !open(static_cast<int64_t>(c))) continue;
      const int64_t size = Flood(g, labels, {static_cast<int64_t>(c)}, next_label, open);
      enclosed += size;
      if (size > best_size) {
        best_size = size;
        best_label = next_label;
      }
      ++next_label;
    }
    if (best_size == 0) {
      return absl::InvalidArgumentError(
          "plan: the walls enclose no floor (an open outline: close the outer walls, or give "
          "the floor's outline)");
    }
    for (size_t c = 0; c < n; ++c) {
      if (labels[c] == best_label) {
        g.flags[c] |= kFloorCell;
      } else if (labels[c] > 0) {
        g.flags[c] |= kPocketCell;
      }
    }
    g.pocket_cells = enclosed - best_size;
    // The walls' own cells next to the floor are floor too (the beams reach their faces, 6.8).
    for (size_t c = 0; c < n; ++c) {
      if (!g.Is(c, kSegmentCell) || g.Is(c, kSolidCell)) continue;
      const int col = g.Col(c), row = g.Row(c);
      const bool by_floor = (col > 0 && labels[c - 1] == best_label) ||
                            (col + 1 < f.width && labels[c + 1] == best_label) ||
                            (row > 0 && labels[c - f.width] == best_label) ||
                            (row + 1 < f.height && labels[c + f.width] == best_label);
      if (by_floor) g.flags[c] |= kFloorCell;
    }
  }

  g.buckets = SegmentBuckets(f, g.segments, 16, cell);
  for (size_t c = 0; c < n; ++c) {
    if (!g.Is(c, kFloorCell)) continue;
    ++g.floor_cells;
    if (g.Is(c, kSegmentCell | kSolidCell)) continue;
    const Eigen::Vector2d centre = g.Center(static_cast<int64_t>(c));
    bool clear = true;
    for (int32_t id : g.buckets.At(centre.x(), centre.y())) {
      if (DistanceToSegment(g.segments[id], centre) < cell) {
        clear = false;
        break;
      }
    }
    if (clear) {
      g.flags[c] |= kCandidateCell;
      g.candidates.push_back(static_cast<int32_t>(c));
    }
  }
  if (g.floor_cells == 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("floor: the outline holds no cell centre at cell = ", cell, " m"));
  }
  if (g.candidates.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("plan: no free cell for a station (every floor cell lies within one cell, ",
                     cell, " m, of a segment or inside a solid)"));
  }
  if (n > static_cast<size_t>(std::numeric_limits<int32_t>::max())) {
    return absl::InvalidArgumentError("cell: too many cells for the candidate index");
  }
  return g;
}

}  // namespace scanforge
