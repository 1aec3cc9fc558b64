#ifndef SCANFORGE_SERVICES_COLLISION_CORRIDOR_INDEX_H_
#define SCANFORGE_SERVICES_COLLISION_CORRIDOR_INDEX_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "Eigen/Core"

namespace scanforge {

// The environment points of one corridor in a uniform voxel grid, stored sorted by cell (z, then
// y, then x fastest) with each cell's start offset, so the points of a box are, per (y, z) row of
// cells, one contiguous run: a box query costs a lookup per row plus the points it returns. Built
// by a counting sort in O(points + cells).
class CorridorIndex {
 public:
  class Builder;

  // Cells are `cell` metres over the points' bounding box; coarser when the box would need more
  // than `max_cells`.
  static CorridorIndex Build(const std::vector<Eigen::Vector3d>& points, double cell,
                             int64_t max_cells = int64_t{1} << 24);

  size_t size() const { return points_.size(); }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  double cell() const { return cell_; }
  int64_t cells() const { return static_cast<int64_t>(nx_) * ny_ * nz_; }
  size_t MemoryBytes() const {
    return points_.capacity() * sizeof(Eigen::Vector3d) +
           (start_.capacity() + block_start_.capacity()) * sizeof(uint32_t);
  }

  // The grid, for tests that decide whole cells (convex_cells.h): cell (x, y, z) spans
  // origin + [x, x + 1] * cell on each axis (up to rounding) and holds the points RowRun gives.
  const Eigen::Vector3d& origin() const { return origin_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }

  // The cells [lo, hi] of each axis that an axis-aligned box touches, clamped to the grid.
  struct CellBox {
    Eigen::Vector3i lo = Eigen::Vector3i::Zero(), hi = Eigen::Vector3i::Constant(-1);
  };
  // False when the box misses the grid (or the index is empty).
  bool CellsOf(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, CellBox* box) const {
    return !points_.empty() &&
           CellRange(lo.x(), hi.x(), origin_.x(), nx_, &box->lo.x(), &box->hi.x()) &&
           CellRange(lo.y(), hi.y(), origin_.y(), ny_, &box->lo.y(), &box->hi.y()) &&
           CellRange(lo.z(), hi.z(), origin_.z(), nz_, &box->lo.z(), &box->hi.z());
  }
  // The cells wholly within an axis-aligned box [lo, hi] (up to rounding), clamped to the grid;
  // false when there are none.
  bool CellsWithin(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, CellBox* box) const {
    if (points_.empty()) return false;
    for (int axis = 0; axis < 3; ++axis) {
      const int n = axis == 0 ? nx_ : axis == 1 ? ny_ : nz_;
      const double a = std::ceil((lo[axis] - origin_[axis]) * inverse_cell_);
      const double b = std::floor((hi[axis] - origin_[axis]) * inverse_cell_) - 1;
      if (b < a || b < 0 || a >= n) return false;
      box->lo[axis] = static_cast<int>(std::max(a, 0.0));
      box->hi[axis] = static_cast<int>(std::min(b, static_cast<double>(n - 1)));
    }
    return true;
  }
  // The points of cells x0..x1 of row (y, z): points()[begin, end), one contiguous run.
  struct Run {
    uint32_t begin = 0, end = 0;
    bool empty() const { return begin == end; }
  };
  Run RowRun(int y, int z, int x0, int x1) const {
    const size_t row = (static_cast<size_t>(z) * ny_ + y) * nx_;
    return {start_[row + x0], start_[row + x1 + 1]};
  }

  // Calls visit(y, z) for each row of `cells` that holds a point in cells lo.x..hi.x, z then y
  // ascending; stops when visit returns false. Rows are skipped a block at a time where the
  // block's rows hold none there: two loads for kBlockRows² rows, where each row takes two.
  template <typename Visit>
  void ForEachOccupiedRow(const CellBox& cells, Visit&& visit) const {
    const int x0 = cells.lo.x(), x1 = cells.hi.x();
    for (int z = cells.lo.z(); z <= cells.hi.z(); ++z) {
      for (int y = cells.lo.y(); y <= cells.hi.y(); ++y) {
        const uint32_t* block = &block_start_[BlockRow(y, z)];
        if (block[x0] == block[x1 + 1]) {
          y |= kBlockRows - 1;  // the last row of the block; the loop steps past it
          continue;
        }
        if (RowRun(y, z, x0, x1).empty()) continue;
        if (!visit(y, z)) return;
      }
    }
  }

  // Calls visit(p) for every point in the axis-aligned box [lo, hi], and possibly for others in
  // the cells it touches; stops early when visit returns false.
  template <typename Visit>
  void ForEachInBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const {
    CellBox cells;
    if (!CellsOf(lo, hi, &cells)) return;
    ForEachOccupiedRow(cells, [&](int y, int z) {
      const Run run = RowRun(y, z, cells.lo.x(), cells.hi.x());
      for (uint32_t i = run.begin; i < run.end; ++i) {
        if (!visit(points_[i])) return false;
      }
      return true;
    });
  }

 private:
  bool CellRange(double lo, double hi, double origin, int n, int* a, int* b) const {
    const double fa = std::floor((lo - origin) * inverse_cell_);
    const double fb = std::floor((hi - origin) * inverse_cell_);
    if (fb < 0 || fa >= n || hi < lo) return false;
    *a = static_cast<int>(std::max(fa, 0.0));
    *b = static_cast<int>(std::min(fb, static_cast<double>(n - 1)));
    return true;
  }

  // The grid over [lo, hi] (none when empty), its cells `cell` or coarser to stay within
  // `max_cells`; no points yet.
  static CorridorIndex Grid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell,
                            int64_t max_cells);
  // The cell (x fastest, then y, then z) that holds p, which must lie in the grid's box.
  uint32_t CellOf(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d c = ((p - origin_) * inverse_cell_).array().floor().max(0.0);
    const int x = std::min(static_cast<int>(c.x()), nx_ - 1);
    const int y = std::min(static_cast<int>(c.y()), ny_ - 1);
    const int z = std::min(static_cast<int>(c.z()), nz_ - 1);
    return static_cast<uint32_t>((static_cast<size_t>(z) * ny_ + y) * nx_ + x);
  }

  // Rows (y, z) are grouped in blocks of kBlockRows × kBlockRows.
  static constexpr int kBlockRows = 4;
  static constexpr int kBlockShift = 2;
  // Where the counts along x of the block that holds row (y, z) begin in block_start_.
  size_t BlockRow(int y, int z) const {
    const int blocks_y = (ny_ + kBlockRows - 1) >> kBlockShift;
    return (static_cast<size_t>(z >> kBlockShift) * blocks_y + (y >> kBlockShift)) * (nx_ + 1);
  }
  // block_start_ from start_.
  void CountBlocks();

  std::vector<Eigen::Vector3d> points_;
  std::vector<uint32_t> start_;  // cells() + 1 offsets into points_
  // Per block of rows, nx + 1 counts: the block's points in cells x' < x of its rows.
  std::vector<uint32_t> block_start_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 0.1;
  double inverse_cell_ = 10;
  int nx_ = 0, ny_ = 0, nz_ = 0;
};

// Fills a CorridorIndex on a grid fixed before the points come (a corridor's box), from points
// added in parts (a corridor's tiles, read on threads of their own) as they are decoded. Each
// point goes straight to its bucket (a range of cells, few enough that their output streams stay
// in cache) and from there to its cell: two moves in all, no pass for the points' bounds nor a
// merged copy of them. The result is the parts' points in order, whatever the threads.
class CorridorIndex::Builder {
 public:
  // Every point added must lie in [lo, hi].
  Builder(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell, size_t parts,
          int64_t max_cells = int64_t{1} << 24);
  ~Builder();
  Builder(const Builder&) = delete;
  Builder& operator=(const Builder&) = delete;

  // Adds p to part `part`; calls for different parts may run at once, for one part not.
  void Add(size_t part, const Eigen::Vector3d& p) {
    Part& into = parts_[part];
    const uint32_t cell = index_.CellOf(p);
    Fill& fill = into.fills[cell >> shift_];
    if (fill.left == 0) NewChunk(into, cell >> shift_);
    const size_t at = kChunkPoints - fill.left--;
    fill.chunk->points[at] = p;
    fill.chunk->cells[at] = cell;
  }

  // The index, built on up to `threads` threads; the builder is spent.
  CorridorIndex Finish(int threads);

 private:
  static constexpr size_t kChunkPoints = 512;
  // Points with their cells: a cell is found once a point (a floor each axis).
  struct Chunk {
    Eigen::Vector3d points[kChunkPoints];
    uint32_t cells[kChunkPoints];
  };
  struct Fill {
    Chunk* chunk = nullptr;
    size_t left = 0;
  };
  // One part's points, bucket by bucket, each bucket a list of chunks (all full but its last).
  struct Part {
    std::vector<Fill> fills;
    std::vector<std::vector<Chunk*>> chunks;
    std::vector<std::unique_ptr<Chunk[]>> slabs;
    size_t slab_left = 0;
  };
  void NewChunk(Part& part, uint32_t bucket);

  CorridorIndex index_;
  int shift_ = 0;
  size_t buckets_ = 0;
  std::vector<Part> parts_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_CORRIDOR_INDEX_H_
