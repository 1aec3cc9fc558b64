#include "services/ground/fill/gap_fill.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/raster/grid_source.h"
#include "services/ground/fill/gap_closing.h"
#include "services/ground/fill/provenance.h"

namespace scanforge {
namespace {

// A cell's state while FillGapsInWindow decides and fills (bits).
constexpr uint8_t kOpen = 1;      // counts as on the grid's border (GapWindow::open_edge)
constexpr uint8_t kSelected = 2;  // to fill
constexpr uint8_t kEnclosed = 4;  // selected as part of an enclosed gap
constexpr uint8_t kVisited = 8;   // reached by the search for groups to fill

// Neighbour directions: west, east, south, north.
constexpr int kDirections = 4;
constexpr std::array<int, kDirections> kDx = {-1, 1, 0, 0};
constexpr std::array<int, kDirections> kDy = {0, 0, -1, 1};

// The coarsest multigrid level is solved directly once it has at most this many unknowns.
constexpr int kCoarsestUnknowns = 64;
constexpr int kMaxLevels = 48;
// Piecewise-constant prolongation makes coarse corrections too small in energy; scaling them
// (over-correction) restores most of the multigrid rate. Any factor > 0 keeps the V-cycle
// symmetric positive definite; 1.8 roughly halved the CG iterations of 1000 x 1000 cell gaps.
constexpr double kOverCorrection = 1.8;

int64_t CellKey(int64_t col, int64_t row) { return (row << 32) | col; }

// One level of the multigrid hierarchy for one gap: the symmetric positive definite system
// diag[i] x[i] - sum_d weight[i][d] x[neighbour[i][d]] = b[i]. Level 0 is the gap's cells in the
// grid; level l + 1 aggregates the 2x2 blocks of level l (piecewise-constant prolongation, Galerkin
// coarse operator), which keeps a 5-point stencil on a masked 2^l-coarser grid. The coefficients
// are small integers (neighbour counts and their sums), so floats hold them exactly.
struct Level {
  std::vector<int32_t> col, row;  // cell coordinates on this level, row-major ascending
  std::vector<float> diag;
  // A missing neighbour points to the cell itself with weight 0, which keeps the loops free of
  // branches and adds nothing in the Galerkin product.
  std::vector<std::array<int32_t, kDirections>> neighbour;
  std::vector<std::array<float, kDirections>> weight;
  std::vector<int32_t> parent;  // index on level + 1 (unused on the coarsest)
  std::vector<double> x, b, r;  // V-cycle work vectors

  int size() const { return static_cast<int>(diag.size()); }

  // Sizes the level for n unknowns, keeping the buffers' capacity from earlier gaps.
  void Reset(int n) {
    col.resize(n);
    row.resize(n);
    diag.assign(n, 0.0f);
    neighbour.resize(n);
    for (int i = 0; i < n; ++i) neighbour[i] = {i, i, i, i};
    weight.assign(n, {0.0f, 0.0f, 0.0f, 0.0f});
    parent.resize(n);
    x.resize(n);
    b.resize(n);
    r.resize(n);
  }

  double Coupled(int i, const double* v) const {
    const std::array<int32_t, kDirections>& n = neighbour[i];
    const std::array<float, kDirections>& w = weight[i];
    return (w[0] * v[n[0]] + w[1] * v[n[1]]) + (w[2] * v[n[2]] + w[3] * v[n[3]]);
  }

  // out = A v.
  void Apply(const double* v, double* out) const {
    for (int i = 0; i < size(); ++i) out[i] = diag[i] * v[i] - Coupled(i, v);
  }

  void ForwardSweep() {
    for (int i = 0; i < size(); ++i) x[i] = (b[i] + Coupled(i, x.data())) / diag[i];
  }
  void BackwardSweep() {
    for (int i = size() - 1; i >= 0; --i) x[i] = (b[i] + Coupled(i, x.data())) / diag[i];
  }
};

// Solves the membrane equation of one gap after another; holds all buffers so that filling many
// gaps allocates (and page-faults) memory only for the largest one.
class GapSolver {
 public:
  explicit GapSolver(const GapFillOptions& options) : options_(options) {}

  // Fills one group of cells to fill (ascending grid indices, each marked kSelected in `state`),
  // which carry their position in `cells` in `local_index`. Returns false, leaving the cells
  // empty, when no data cell borders the group.
  bool Fill(HeightGrid& grid, const std::vector<int64_t>& cells,
            const std::vector<int32_t>& local_index, const std::vector<uint8_t>& state,
            int& iterations) {
    const int width = grid.width();
    std::vector<float>& values = grid.values();
    const int n = static_cast<int>(cells.size());
    if (levels_.empty()) levels_.emplace_back();
    Level& top = levels_[0];
    top.Reset(n);
    data_count_.assign(n, 0.0f);
    rhs_.assign(n, 0.0);
    double total_sum = 0, total_count = 0;
    for (int i = 0; i < n; ++i) {
      const int col = static_cast<int>(cells[i] % width);
      const int row = static_cast<int>(cells[i] / width);
      top.col[i] = col;
      top.row[i] = row;
      for (int d = 0; d < kDirections; ++d) {
        const int c = col + kDx[d];
        const int r = row + kDy[d];
        if (!grid.frame().Contains(c, r)) continue;  // grid border: zero-slope edge
        const int64_t index = static_cast<int64_t>(r) * width + c;
        const float v = values[index];
        if (std::isnan(v)) {
          // A cell left empty is an edge like the border's.
          if ((state[index] & kSelected) == 0) continue;
          // A neighbour to fill belongs to the same 4-connected group.
          top.neighbour[i][d] = local_index[index];
          top.weight[i][d] = 1;
        } else {
          rhs_[i] += v;
          data_count_[i] += 1;
        }
        top.diag[i] += 1;
      }
      total_sum += rhs_[i];
      total_count += data_count_[i];
    }
    if (total_count == 0) return false;
    // Solve for the offset from the mean boundary height so the tolerance is relative to the
    // boundary's variation rather than to the absolute heights.
    const double offset = total_sum / total_count;
    for (int i = 0; i < n; ++i) rhs_[i] -= offset * data_count_[i];

    BuildHierarchy();
    iterations = Solve();
    for (int i = 0; i < n; ++i) values[cells[i]] = static_cast<float>(offset + x_[i]);
    return true;
  }

 private:
  // Aggregates levels_[l] into levels_[l + 1] and fills levels_[l].parent.
  void Coarsen(size_t l) {
    if (levels_.size() <= l + 1) levels_.emplace_back();
    Level& fine = levels_[l];
    Level& coarse = levels_[l + 1];
    const int n = fine.size();
    keys_.resize(n);
    for (int i = 0; i < n; ++i) keys_[i] = CellKey(fine.col[i] >> 1, fine.row[i] >> 1);
    unique_keys_ = keys_;
    std::sort(unique_keys_.begin(), unique_keys_.end());
    unique_keys_.erase(std::unique(unique_keys_.begin(), unique_keys_.end()), unique_keys_.end());

    coarse.Reset(static_cast<int>(unique_keys_.size()));
    for (int c = 0; c < coarse.size(); ++c) {
      coarse.col[c] = static_cast<int32_t>(unique_keys_[c] & 0xffffffff);
      coarse.row[c] = static_cast<int32_t>(unique_keys_[c] >> 32);
    }
    // Along a fine row the parents ascend: search once per row, then step forward.
    size_t at = 0;
    for (int i = 0; i < n; ++i) {
      if (i == 0 || fine.row[i] != fine.row[i - 1]) {
        at = std::lower_bound(unique_keys_.begin(), unique_keys_.end(), keys_[i]) -
             unique_keys_.begin();
      } else {
        while (unique_keys_[at] < keys_[i]) ++at;
      }
      fine.parent[i] = static_cast<int32_t>(at);
    }
    // Galerkin product P^T A P for piecewise-constant P: diagonal entries sum the block's fine
    // entries (couplings inside the block subtract), couplings between blocks add up. A fine
    // coupling that crosses a block edge in direction d joins the blocks adjacent in direction d.
    for (int i = 0; i < n; ++i) {
      const int p = fine.parent[i];
      coarse.diag[p] += fine.diag[i];
      for (int d = 0; d < kDirections; ++d) {
        const int q = fine.parent[fine.neighbour[i][d]];
        if (q == p) {
          coarse.diag[p] -= fine.weight[i][d];
        } else {
          coarse.neighbour[p][d] = q;
          coarse.weight[p][d] += fine.weight[i][d];
        }
      }
    }
  }

  void BuildHierarchy() {
    depth_ = 1;
    while (levels_[depth_ - 1].size() > kCoarsestUnknowns && depth_ < kMaxLevels) {
      Coarsen(depth_ - 1);
      ++depth_;
    }
    const Level& last = levels_[depth_ - 1];
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(last.size(), last.size());
    for (int i = 0; i < last.size(); ++i) {
      a(i, i) = last.diag[i];
      for (int d = 0; d < kDirections; ++d) {
        a(i, last.neighbour[i][d]) -= last.weight[i][d];
      }
    }
    coarsest_.compute(a);
  }

  static double Dot(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
  }

  // Conjugate gradients on level 0 for rhs_, from zero into x_, preconditioned with a symmetric
  // V-cycle (forward Gauss-Seidel before and backward Gauss-Seidel after each coarse correction,
  // exact solve on the coarsest level). Returns the iteration count.
  int Solve() {
    const Level& top = levels_[0];
    const int n = top.size();
    x_.assign(n, 0.0);
    r_ = rhs_;
    z_.resize(n);
    q_.resize(n);
    const double rhs_norm = std::sqrt(Dot(rhs_, rhs_));
    if (rhs_norm == 0) return 0;
    const double goal = options_.tolerance * rhs_norm;
    Precondition();
    p_ = z_;
    double rz = Dot(r_, z_);
    for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
      top.Apply(p_.data(), q_.data());
      const double pq = Dot(p_, q_);
      if (!(pq > 0)) return iteration;  // breakdown: converged to round-off
      const double alpha = rz / pq;
      for (int i = 0; i < n; ++i) {
        x_[i] += alpha * p_[i];
        r_[i] -= alpha * q_[i];
      }
      if (std::sqrt(Dot(r_, r_)) <= goal) return iteration;
      Precondition();
      const double rz_next = Dot(r_, z_);
      const double beta = rz_next / rz;
      rz = rz_next;
      for (int i = 0; i < n; ++i) p_[i] = z_[i] + beta * p_[i];
    }
    return options_.max_iterations;
  }

  // z_ = V-cycle(r_).
  void Precondition() {
    levels_[0].b.swap(r_);
    VCycle(0);
    levels_[0].b.swap(r_);
    z_.swap(levels_[0].x);
  }

  void VCycle(int l) {
    Level& level = levels_[l];
    if (l + 1 == depth_) {
      const Eigen::Map<const Eigen::VectorXd> b(level.b.data(), level.size());
      Eigen::Map<Eigen::VectorXd>(level.x.data(), level.size()) = coarsest_.solve(b);
      return;
    }
    std::fill(level.x.begin(), level.x.end(), 0.0);
    for (int s = 0; s < options_.smoothing_sweeps; ++s) level.ForwardSweep();
    level.Apply(level.x.data(), level.r.data());
    Level& coarse = levels_[l + 1];
    std::fill(coarse.b.begin(), coarse.b.end(), 0.0);
    for (int i = 0; i < level.size(); ++i) coarse.b[level.parent[i]] += level.b[i] - level.r[i];
    VCycle(l + 1);
    for (int i = 0; i < level.size(); ++i) {
      level.x[i] += kOverCorrection * coarse.x[level.parent[i]];
    }
    for (int s = 0; s < options_.smoothing_sweeps; ++s) level.BackwardSweep();
  }

  const GapFillOptions& options_;
  std::vector<Level> levels_;
  int depth_ = 0;
  Eigen::LDLT<Eigen::MatrixXd> coarsest_;
  std::vector<float> data_count_;
  std::vector<double> rhs_, x_, r_, z_, p_, q_;
  std::vector<int64_t> keys_, unique_keys_;
};

absl::Status Validate(const HeightGrid& grid, const GapFillOptions& options) {
  if (!std::isfinite(options.max_hole_area_m2) || options.max_hole_area_m2 < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_hole_area_m2 must be finite and >= 0, got ", options.max_hole_area_m2));
  }
  if (!std::isfinite(options.max_gap_width_m) || options.max_gap_width_m < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_gap_width_m must be finite and >= 0, got ", options.max_gap_width_m));
  }
  if (!(options.tolerance > 0 && options.tolerance < 1)) {
    return absl::InvalidArgumentError(
        absl::StrCat("tolerance must be in (0, 1), got ", options.tolerance));
  }
  if (options.max_iterations < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_iterations must be >= 1, got ", options.max_iterations));
  }
  if (options.smoothing_sweeps < 1 || options.smoothing_sweeps > 16) {
    return absl::InvalidArgumentError(
        absl::StrCat("smoothing_sweeps must be in [1, 16], got ", options.smoothing_sweeps));
  }
  const GridFrame& frame = grid.frame();
  if (!std::isfinite(frame.resolution) || frame.resolution <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("grid resolution must be finite and > 0, got ", frame.resolution));
  }
  if (frame.width < 0 || frame.height < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("grid size must not be negative, got ", frame.width, "x", frame.height));
  }
  if (frame.cells() > std::numeric_limits<int32_t>::max()) {
    return absl::InvalidArgumentError(
        absl::StrCat("grid has ", frame.cells(), " cells, more than 2^31 - 1"));
  }
  if (static_cast<int64_t>(grid.values().size()) != frame.cells()) {
    return absl::InvalidArgumentError(absl::StrCat("grid holds ", grid.values().size(),
                                                   " values for a ", frame.width, "x", frame.height,
                                                   " frame"));
  }
  const std::vector<float>& values = grid.values();
  for (size_t i = 0; i < values.size(); ++i) {
    if (std::isinf(values[i])) {
      return absl::InvalidArgumentError(
          absl::StrCat("infinite height at column ", i % frame.width, ", row ", i / frame.width));
    }
  }
  return absl::OkStatus();
}

// Collects into `cells` the 4-connected component of `seed` among the cells for which
// member(index) holds, marking each with mark(index) (which must make member false).
template <typename Member, typename Mark>
void Collect(const GridFrame& frame, int64_t seed, Member&& member, Mark&& mark,
             std::vector<int64_t>& cells, std::vector<int64_t>& stack) {
  cells.clear();
  mark(seed);
  stack.push_back(seed);
  while (!stack.empty()) {
    const int64_t index = stack.back();
    stack.pop_back();
    cells.push_back(index);
    const int col = static_cast<int>(index % frame.width);
    const int row = static_cast<int>(index / frame.width);
    for (int d = 0; d < kDirections; ++d) {
      const int c = col + kDx[d];
      const int r = row + kDy[d];
      if (!frame.Contains(c, r)) continue;
      const int64_t next = static_cast<int64_t>(r) * frame.width + c;
      if (member(next)) {
        mark(next);
        stack.push_back(next);
      }
    }
  }
}

}  // namespace

absl::StatusOr<GapFillStats> FillGaps(HeightGrid& grid, const GapFillOptions& options,
                                      std::vector<uint8_t>* provenance) {
  if (absl::Status status = Validate(grid, options); !status.ok()) return status;
  const GridFrame& frame = grid.frame();
  GapWindow known;
  if (options.max_gap_width_m > 0) {
    absl::StatusOr<std::vector<uint8_t>> narrow =
        NarrowGapCells(InMemoryGridSource(grid), {0, 0, frame.width, frame.height},
                       ClosingRadiusCells(options.max_gap_width_m, frame.resolution));
    if (!narrow.ok()) return narrow.status();
    known.narrow = *std::move(narrow);
  }
  std::vector<uint8_t> measured;
  if (provenance != nullptr) {
    measured.resize(grid.values().size());
    for (size_t i = 0; i < measured.size(); ++i) measured[i] = !std::isnan(grid.values()[i]);
  }
  absl::StatusOr<GapFillStats> stats = FillGapsInWindow(grid, options, GapScope(), known);
  if (!stats.ok() || provenance == nullptr) return stats;
  provenance->resize(measured.size());
  for (size_t i = 0; i < measured.size(); ++i) {
    (*provenance)[i] = ProvenanceOf(measured[i], !std::isnan(grid.values()[i]),
                                    !known.narrow.empty() && known.narrow[i]);
  }
  return stats;
}

absl::StatusOr<GapFillStats> FillGapsInWindow(HeightGrid& grid, const GapFillOptions& options,
                                              const GapScope& scope, const GapWindow& known) {
  const auto start = std::chrono::steady_clock::now();
  if (absl::Status status = Validate(grid, options); !status.ok()) return status;
  const GridFrame& frame = grid.frame();
  const int64_t cell_count = frame.cells();
  if (!known.narrow.empty() && static_cast<int64_t>(known.narrow.size()) != cell_count) {
    return absl::InvalidArgumentError(absl::StrCat("narrow-gap mask of ", known.narrow.size(),
                                                   " cells for a window of ", cell_count));
  }
  for (const auto& [index, height] : known.open_edge) {
    if (index < 0 || index >= cell_count || !std::isnan(grid.values()[index])) {
      return absl::InvalidArgumentError(
          absl::StrCat("open edge cell ", index, " is not a no-data cell of the window"));
    }
  }

  GapFillStats stats;
  std::vector<float>& values = grid.values();
  const int width = grid.width();
  const int height = grid.height();
  const double cell_area = frame.resolution * frame.resolution;
  // Slack so that a gap of exactly max_hole_area_m2 is not lost to rounding of cells * area.
  const double max_area = options.max_hole_area_m2 * (1 + 1e-9);
  auto in_scope = [&](int64_t index) {
    return scope.Contains(static_cast<int>(index % width), static_cast<int>(index / width));
  };
  auto narrow = [&](int64_t index) { return !known.narrow.empty() && known.narrow[index] != 0; };

  std::vector<uint8_t> state(cell_count, 0);
  for (const auto& [index, height] : known.open_edge) state[index] = kOpen;
  // Which cells to fill: whole enclosed gaps, and the narrow cells of the others.
  // local_index: visited marker here, each cell's index within its group when it is solved.
  std::vector<int32_t> local_index;
  std::vector<int64_t> cells, stack;
  for (int64_t seed = 0; seed < cell_count; ++seed) {
    if (!std::isnan(values[seed])) {
      stats.cells_measured += in_scope(seed);
      continue;
    }
    if (local_index.empty()) local_index.assign(cell_count, -1);
    if (local_index[seed] != -1) continue;
    Collect(
        frame, seed, [&](int64_t i) { return local_index[i] == -1 && std::isnan(values[i]); },
        [&](int64_t i) { local_index[i] = 0; }, cells, stack);
    bool touches_border = false, inside = false;
    for (int64_t index : cells) {
      const int col = static_cast<int>(index % width);
      const int row = static_cast<int>(index / width);
      touches_border = touches_border || col == 0 || row == 0 || col == width - 1 ||
                       row == height - 1 || (state[index] & kOpen) != 0;
      inside = inside || in_scope(index);
    }
    if (!inside) continue;
    if (touches_border && !options.fill_border_holes) {
      for (int64_t index : cells) {
        if (narrow(index)) state[index] |= kSelected;
      }
      continue;
    }
    stats.holes_found += in_scope(seed);
    if (options.max_hole_area_m2 > 0 && static_cast<double>(cells.size()) * cell_area > max_area) {
      continue;
    }
    for (int64_t index : cells) state[index] |= kSelected | kEnclosed;
  }
  // Narrow cells at the window's edge take the overview's height: the bound of a narrow gap that
  // runs on beyond the window.
  for (const auto& [index, height] : known.open_edge) {
    if ((state[index] & kSelected) == 0 || std::isnan(height)) continue;
    values[index] = height;
    state[index] = 0;
  }

  GapSolver solver(options);
  for (int64_t seed = 0; seed < cell_count; ++seed) {
    if ((state[seed] & (kSelected | kVisited)) != kSelected) continue;
    Collect(
        frame, seed, [&](int64_t i) { return (state[i] & (kSelected | kVisited)) == kSelected; },
        [&](int64_t i) { state[i] |= kVisited; }, cells, stack);
    int64_t inside = 0, inside_narrow = 0;
    for (int64_t index : cells) {
      if (!in_scope(index)) continue;
      ++inside;
      inside_narrow += narrow(index);
    }
    if (inside == 0) continue;
    std::sort(cells.begin(), cells.end());
    for (size_t i = 0; i < cells.size(); ++i) local_index[cells[i]] = static_cast<int32_t>(i);
    int iterations = 0;
    if (!solver.Fill(grid, cells, local_index, state, iterations)) continue;
    // An enclosed gap is one group by itself: it holds every no-data cell around it.
    if ((state[seed] & kEnclosed) != 0) stats.holes_filled += in_scope(seed);
    stats.cells_filled += inside;
    stats.cells_interpolated += inside_narrow;
    stats.max_iterations = std::max(stats.max_iterations, iterations);
  }
  for (int64_t i = 0; i < cell_count; ++i)
    stats.cells_left_empty += std::isnan(values[i]) && in_scope(i);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace scanforge
