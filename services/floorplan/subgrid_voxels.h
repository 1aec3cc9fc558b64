#ifndef SCANFORGE_SERVICES_FLOORPLAN_SUBGRID_VOXELS_H_
#define SCANFORGE_SERVICES_FLOORPLAN_SUBGRID_VOXELS_H_

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "Eigen/Core"
#include "services/floorplan/voxel_frame.h"

namespace scanforge {

// One sub-grid of the tri-state voxel grid (thesis §4.2.1), two bits a voxel: `full` (a point
// lies in it) and `traversed` (a ray passed through it). The state is F if full, else E if
// traversed, else U; bits are only ever set, so the priority F ≫ E ≫ U holds whatever order rays
// are traced in, and rays may be traced from several threads at once.
class SubgridVoxels {
 public:
  SubgridVoxels(const VoxelFrame& frame, int col0, int row0, int cols, int rows);

  int col0() const { return col0_; }
  int row0() const { return row0_; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int levels() const { return levels_; }
  // A voxel's index inside the sub-grid; (li, lj) are the column's offsets from (col0, row0).
  // Voxels lie in bricks of 8 × 8 × 8 (two cache lines with both bits): a ray runs mostly
  // sideways, and in columns of voxels every step across one would load a line of its own.
  uint32_t Local(int li, int lj, int k) const {
    const uint32_t brick =
        (static_cast<uint32_t>(lj >> kBrickShift) * brick_cols_ + (li >> kBrickShift)) *
            brick_levels_ +
        (k >> kBrickShift);
    return brick << (3 * kBrickShift) | static_cast<uint32_t>(lj & kBrickMask) << 6 |
           static_cast<uint32_t>(li & kBrickMask) << 3 | static_cast<uint32_t>(k & kBrickMask);
  }
  // The inverse of Local.
  void Unpack(uint32_t local, int* li, int* lj, int* k) const {
    const uint32_t brick = local >> (3 * kBrickShift);
    const uint32_t column = brick / brick_levels_;
    *k = static_cast<int>((brick % brick_levels_) << kBrickShift | (local & kBrickMask));
    *li = static_cast<int>((column % brick_cols_) << kBrickShift | (local >> 3 & kBrickMask));
    *lj = static_cast<int>((column / brick_cols_) << kBrickShift | (local >> 6 & kBrickMask));
  }
  // Calls fn(neighbour) for `local` and each of its 26 neighbours inside the sub-grid; stops
  // when fn returns true, and says whether it did.
  template <typename Fn>
  bool AnyAround(uint32_t local, Fn&& fn) const {
    int li, lj, k;
    Unpack(local, &li, &lj, &k);
    for (int j = std::max(lj - 1, 0); j <= std::min(lj + 1, rows_ - 1); ++j) {
      for (int i = std::max(li - 1, 0); i <= std::min(li + 1, cols_ - 1); ++i) {
        for (int kk = std::max(k - 1, 0); kk <= std::min(k + 1, levels_ - 1); ++kk) {
          if (fn(Local(i, j, kk))) return true;
        }
      }
    }
    return false;
  }
  bool InSubgrid(int i, int j, int k) const {
    return i >= col0_ && j >= row0_ && k >= 0 && i < col0_ + cols_ && j < row0_ + rows_ &&
           k < levels_;
  }

  void SetFull(uint32_t local) { Set(kFull, local); }
  void ClearFull(uint32_t local) { bits_[Word(kFull, local)] &= ~Bit(local); }  // single-threaded
  bool full(uint32_t local) const { return Get(kFull, local); }
  bool traversed(uint32_t local) const { return Get(kTraversed, local); }

  // Marks every voxel of the segment from `origin` to `end` (metres from the frame's minimum
  // corner) that lies in this sub-grid as traversed, except the one `end` lies in (a full voxel
  // too: it is E should its points turn out to be moving objects), walking from `end` back to
  // the origin. With a `seen` plane it stops after saturated_run voxels in a row that rays traced
  // with the same plane marked already (a scan's rays converge on its origin, so near it they
  // all run through the same voxels). `seen` belongs to one thread and one batch of rays, so
  // where a ray stops does not depend on the other threads: the grid is the same on every run.
  // Null traces the whole segment.
  void Trace(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, int saturated_run,
             class SeenPlane* seen);

 private:
  // The two bits of a voxel lie in neighbouring words, so a step of a ray loads one cache line.
  static constexpr size_t kFull = 0, kTraversed = 1;
  static uint64_t Bit(uint32_t local) { return uint64_t{1} << (local & 63); }
  static size_t Word(size_t state, uint32_t local) { return 2 * (local >> 6) + state; }
  void Set(size_t state, uint32_t local) {
    std::atomic_ref<uint64_t> word(bits_[Word(state, local)]);
    if ((word.load(std::memory_order_relaxed) & Bit(local)) == 0) {
      word.fetch_or(Bit(local), std::memory_order_relaxed);
    }
  }
  bool Get(size_t state, uint32_t local) const {
    return (std::atomic_ref<const uint64_t>(bits_[Word(state, local)])
                .load(std::memory_order_relaxed) &
            Bit(local)) != 0;
  }

  static constexpr int kBrickShift = 3;  // Local's bricks: 8 voxels a side
  static constexpr int kBrickMask = (1 << kBrickShift) - 1;

  friend class SeenPlane;
  double size_;
  int col0_, row0_, cols_, rows_, levels_;
  uint32_t brick_cols_, brick_levels_;
  std::vector<uint64_t> bits_;  // per 64 voxels: the full word, then the traversed one
};

// One thread's marks for a batch of rays (SubgridVoxels::Trace), cleared between batches in time
// proportional to what the batch marked.
class SeenPlane {
 public:
  explicit SeenPlane(const SubgridVoxels& voxels) : bits_(voxels.bits_.size() / 2, 0) {}
  // Marks `local`; whether it was marked already.
  bool TestAndSet(uint32_t local) {
    uint64_t& word = bits_[local >> 6];
    const uint64_t bit = uint64_t{1} << (local & 63);
    if (word & bit) return true;
    if (word == 0) touched_.push_back(local >> 6);
    word |= bit;
    return false;
  }
  void Clear() {
    for (uint32_t w : touched_) bits_[w] = 0;
    touched_.clear();
  }

 private:
  std::vector<uint64_t> bits_;
  std::vector<uint32_t> touched_;
};

inline void SubgridVoxels::Trace(const Eigen::Vector3f& origin, const Eigen::Vector3f& end,
                                 int saturated_run, SeenPlane* seen) {
  // From the end back towards the origin, in voxel units of this sub-grid: p(t) = e + t (o - e).
  const Eigen::Vector3d o(origin.x() / size_ - col0_, origin.y() / size_ - row0_,
                          origin.z() / size_);
  const Eigen::Vector3d e(end.x() / size_ - col0_, end.y() / size_ - row0_, end.z() / size_);
  const Eigen::Vector3d d = o - e;
  const double length = d.norm();
  if (length <= 0) return;
  const Eigen::Vector3d box(cols_, rows_, levels_);
  double t0 = 0, t1 = 1;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (e[a] < 0 || e[a] > box[a]) return;
      continue;
    }
    double lo = -e[a] / d[a], hi = (box[a] - e[a]) / d[a];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  if (t0 >= t1) return;
  const Eigen::Vector3d start = e + d * t0;
  int v[3], step[3];
  double next[3], delta[3];
  for (int a = 0; a < 3; ++a) {
    v[a] = std::clamp(static_cast<int>(std::floor(start[a])), 0, static_cast<int>(box[a]) - 1);
    step[a] = d[a] > 0 ? 1 : -1;
    if (std::abs(d[a]) < 1e-12) {
      next[a] = delta[a] = std::numeric_limits<double>::infinity();
    } else {
      delta[a] = 1.0 / std::abs(d[a]);
      next[a] = ((v[a] + (d[a] > 0)) - e[a]) / d[a];
    }
  }
  // The DDA runs away from `end`, so only its first voxel can be the one `end` lies in.
  bool skip = v[0] == static_cast<int>(std::floor(e[0])) &&
              v[1] == static_cast<int>(std::floor(e[1])) &&
              v[2] == static_cast<int>(std::floor(e[2]));
  // In registers from here: the step's axis and position no longer wait on stores to an array.
  int vx = v[0], vy = v[1], vz = v[2];
  const int sx = step[0], sy = step[1], sz = step[2];
  double nx = next[0], ny = next[1], nz = next[2];
  const double dx = delta[0], dy = delta[1], dz = delta[2];
  int run = 0;  // voxels in a row that the batch's other rays had marked already
  while (true) {
    if (!skip) {
      const uint32_t local = Local(vx, vy, vz);
      Set(kTraversed, local);
      if (full(local) || seen == nullptr || !seen->TestAndSet(local)) {
        run = 0;
      } else if (++run >= saturated_run) {
        // Towards its origin a scan's rays converge: once a ray runs through voxels its
        // neighbours have all marked already, the rest of its way is marked too.
        return;
      }
    }
    skip = false;
    if (nx < ny && nx < nz) {
      if (nx >= t1) return;
      vx += sx;
      nx += dx;
      if (static_cast<unsigned>(vx) >= static_cast<unsigned>(cols_)) return;
    } else if (!(nx < ny) && ny < nz) {
      if (ny >= t1) return;
      vy += sy;
      ny += dy;
      if (static_cast<unsigned>(vy) >= static_cast<unsigned>(rows_)) return;
    } else {
      if (nz >= t1) return;
      vz += sz;
      nz += dz;
      if (static_cast<unsigned>(vz) >= static_cast<unsigned>(levels_)) return;
    }
  }
}

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_SUBGRID_VOXELS_H_
