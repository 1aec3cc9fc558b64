#include "services/scanplan/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/util/parallel_for.h"

namespace scanforge {
namespace {

// Distance along the unit direction d from the station to the line of `p`-`q`.
double RayDistance(const Eigen::Vector2d& d, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const Eigen::Vector2d e = q - p;
  return (p.x() * e.y() - p.y() * e.x()) / (d.x() * e.y() - d.y() * e.x());
}

}  // namespace

VisibilityComputer::VisibilityComputer(const PlanGrid& grid, const CoverageModel& model)
    : grid_(grid), model_(model), crossings_(2 * model.reach() + 1) {}

void VisibilityComputer::AddPiece(const Eigen::Vector2d& p0, const Eigen::Vector2d& q0) {
  Eigen::Vector2d p = p0, q = q0;
  const double cross = p.x() * q.y() - p.y() * q.x();
  // Aligned with the station: no angular width, no occlusion (§6.2.2's special case).
  if (std::abs(cross) <= 1e-12 * p.norm() * q.norm()) return;
  if (cross < 0) std::swap(p, q);
  double a0 = std::atan2(p.y(), p.x());
  double a1 = std::atan2(q.y(), q.x());
  if (a1 >= a0) {
    pieces_.push_back({p, q, a0, a1});
  } else if (a0 == M_PI) {
    pieces_.push_back({p, q, -M_PI, a1});
  } else if (a1 == -M_PI) {
    pieces_.push_back({p, q, a0, M_PI});
  } else {
    // Across the cut at ±π: split where the segment crosses the negative x axis.
    const double t = p.y() / (p.y() - q.y());
    const Eigen::Vector2d m(p.x() + t * (q.x() - p.x()), 0.0);
    pieces_.push_back({p, m, a0, M_PI});
    pieces_.push_back({m, q, -M_PI, a1});
  }
}

void VisibilityComputer::BuildPolygon() {
  angles_.clear();
  for (const Piece& piece : pieces_) {
    angles_.push_back(piece.a0);
    angles_.push_back(piece.a1);
  }
  std::sort(angles_.begin(), angles_.end());
  angles_.erase(std::unique(angles_.begin(), angles_.end()), angles_.end());
  by_start_.resize(pieces_.size());
  for (size_t i = 0; i < pieces_.size(); ++i) by_start_[i] = static_cast<int32_t>(i);
  std::sort(by_start_.begin(), by_start_.end(),
            [&](int32_t a, int32_t b) { return pieces_[a].a0 < pieces_[b].a0; });
  active_.clear();
  polygon_.clear();
  size_t next = 0;
  for (size_t k = 0; k + 1 < angles_.size(); ++k) {
    const double lo = angles_[k], hi = angles_[k + 1];
    while (next < by_start_.size() && pieces_[by_start_[next]].a0 <= lo) {
      active_.push_back(by_start_[next++]);
    }
    // No event lies strictly inside (lo, hi): a piece started by lo and not ended at lo spans it.
    active_.erase(std::remove_if(active_.begin(), active_.end(),
                                 [&](int32_t i) { return pieces_[i].a1 <= lo; }),
                  active_.end());
    const Eigen::Vector2d d_lo(std::cos(lo), std::sin(lo));
    const Eigen::Vector2d d_hi(std::cos(hi), std::sin(hi));
    const Eigen::Vector2d mid = (d_lo + d_hi).normalized();
    // The grid's segments are split where they cross (BuildPlanGrid), so the nearest one along
    // the interval's middle ray is the nearest over the whole interval.
    int32_t best = -1;
    double best_t = std::numeric_limits<double>::infinity();
    for (int32_t i : active_) {
      const double t = RayDistance(mid, pieces_[i].p, pieces_[i].q);
      if (t > 0 && t < best_t) {
        best_t = t;
        best = i;
      }
    }
    if (best < 0) continue;
    const Piece& piece = pieces_[best];
    polygon_.push_back(RayDistance(d_lo, piece.p, piece.q) * d_lo);
    polygon_.push_back(RayDistance(d_hi, piece.p, piece.q) * d_hi);
  }
}

void VisibilityComputer::FillRows(int64_t cell, std::vector<VisibilityRun>& runs, double* total) {
  const int reach = model_.reach();
  const double inv = 1.0 / model_.cell();
  for (std::vector<double>& row : crossings_) row.clear();
  for (size_t i = 0, j = polygon_.size() - 1; i < polygon_.size(); j = i++) {
    const Eigen::Vector2d u = polygon_[j] * inv, v = polygon_[i] * inv;
    if (u.y() == v.y()) continue;
    const double y_lo = std::min(u.y(), v.y()), y_hi = std::max(u.y(), v.y());
    const int r0 = std::max(-reach, static_cast<int>(std::ceil(y_lo)));
    const int r1 = std::min(reach, static_cast<int>(std::ceil(y_hi)) - 1);
    for (int r = r0; r <= r1; ++r) {
      crossings_[r + reach].push_back(u.x() + (r - u.y()) * (v.x() - u.x()) / (v.y() - u.y()));
    }
  }
  const GridFrame& f = grid_.frame;
  const int col = grid_.Col(cell), row = grid_.Row(cell);
  const double cos_max = model_.cos_max_incidence();
  double sum = 0;
  for (int dy = -reach; dy <= reach; ++dy) {
    if (row + dy < 0 || row + dy >= f.height) continue;
    std::vector<double>& xs = crossings_[dy + reach];
    std::sort(xs.begin(), xs.end());
    const float* c_row = model_.Row(dy);
    const int64_t base = grid_.Index(0, row + dy);
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int dx0 = std::max({-reach, -col, static_cast<int>(std::ceil(xs[k]))});
      const int dx1 = std::min({reach, f.width - 1 - col, static_cast<int>(std::floor(xs[k + 1]))});
      int start = 0, length = 0;
      const auto close = [&] {
        if (length > 0) {
          runs.push_back({static_cast<int16_t>(dy), static_cast<int16_t>(start),
                          static_cast<int16_t>(length)});
        }
        length = 0;
      };
      for (int dx = dx0; dx <= dx1; ++dx) {
        const int64_t c = base + col + dx;
        bool seen = model_.InRange(dy, dx) && grid_.Is(c, kFloorCell);
        if (seen && grid_.Is(c, kSegmentCell)) {
          // (6.8): the beam meets the segment at α from its normal; cos α = |e × u| / |u|.
          const PlanSegment& s = grid_.segments[grid_.cell_segment[c]];
          const Eigen::Vector2d e = (s.b - s.a).normalized();
          seen = std::abs(e.x() * dy - e.y() * dx) >=
                 cos_max * std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy);
        }
        if (!seen) {
          close();
          continue;
        }
        if (length == 0) start = dx;
        ++length;
        sum += c_row[dx + reach];
      }
      close();
    }
  }
  *total = sum;
}

double VisibilityComputer::Compute(int64_t cell, std::vector<VisibilityRun>& runs) {
  runs.clear();
  const Eigen::Vector2d o = grid_.Center(cell);
  // A square just beyond the farthest cell in range closes the polygon where no segment does.
  const double half = (model_.reach() + 1) * model_.cell();
  grid_.buckets.Query(o.x() - half, o.y() - half, o.x() + half, o.y() + half, nearby_);
  pieces_.clear();
  for (int32_t id : nearby_) AddPiece(grid_.segments[id].a - o, grid_.segments[id].b - o);
  const Eigen::Vector2d corners[4] = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  for (int i = 0; i < 4; ++i) AddPiece(corners[i], corners[(i + 1) % 4]);
  BuildPolygon();
  double total = 0;
  FillRows(cell, runs, &total);
  return total;
}

int64_t VisibilitySet::run_count() const {
  int64_t n = 0;
  for (const std::vector<VisibilityRun>& chunk : chunks_) n += static_cast<int64_t>(chunk.size());
  return n;
}

double VisibilitySet::MiB() const {
  return (run_count() * sizeof(VisibilityRun) +
          size() * (sizeof(int64_t) + 2 * sizeof(uint32_t) + sizeof(double))) /
         (1024.0 * 1024.0);
}

absl::StatusOr<VisibilitySet> VisibilitySet::Compute(const PlanGrid& grid,
                                                     const CoverageModel& model,
                                                     const std::vector<int64_t>& cells,
                                                     int threads) {
  VisibilitySet set;
  set.cells_ = cells;
  set.begin_.resize(cells.size());
  set.count_.resize(cells.size());
  set.totals_.resize(cells.size());
  set.chunks_.resize((cells.size() + kChunk - 1) / kChunk);
  absl::Status status = ParallelFor(set.chunks_.size(), threads, [&](size_t chunk) {
    VisibilityComputer computer(grid, model);
    std::vector<VisibilityRun> runs;
    std::vector<VisibilityRun>& out = set.chunks_[chunk];
    const size_t end = std::min(cells.size(), (chunk + 1) * kChunk);
    for (size_t i = chunk * kChunk; i < end; ++i) {
      set.totals_[i] = computer.Compute(cells[i], runs);
      set.begin_[i] = static_cast<uint32_t>(out.size());
      set.count_[i] = static_cast<uint32_t>(runs.size());
      out.insert(out.end(), runs.begin(), runs.end());
    }
    out.shrink_to_fit();
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  return set;
}

float CoverageAt(const PlanGrid& grid, const CoverageModel& model, int64_t station_cell,
                 absl::Span<const VisibilityRun> runs, int64_t cell) {
  const int dy = grid.Row(cell) - grid.Row(station_cell);
  const int dx = grid.Col(cell) - grid.Col(station_cell);
  if (std::abs(dy) > model.reach() || std::abs(dx) > model.reach()) return 0;
  auto it = std::lower_bound(runs.begin(), runs.end(), dy,
                             [](const VisibilityRun& r, int v) { return r.dy < v; });
  for (; it != runs.end() && it->dy == dy; ++it) {
    if (dx >= it->x0 && dx < it->x0 + it->length) return model.c(dy, dx);
  }
  return 0;
}

}  // namespace scanforge
