#ifndef SCANFORGE_SERVICES_FLOORPLAN_SUBGRID_VOXELS_H_
#define SCANFORGE_SERVICES_FLOORPLAN_SUBGRID_VOXELS_H_

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <type_traits>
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
  // Null traces the whole segment, and skips each brick whose every voxel is traversed already:
  // the ray has nothing to write there, and bits are only set, so the grid is the one of tracing
  // every voxel of every ray, whatever order they are traced in.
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
  // Set(kTraversed, local), and the brick's mark once that was its last unmarked voxel. Another
  // thread completing the brick at the same moment may leave the mark unset, which costs only
  // the skips (the grid is the same).
  void Traverse(uint32_t local) {
    std::atomic_ref<uint64_t> word(bits_[Word(kTraversed, local)]);
    if ((word.load(std::memory_order_relaxed) & Bit(local)) != 0) return;
    word.fetch_or(Bit(local), std::memory_order_relaxed);
    if (word.load(std::memory_order_relaxed) != ~uint64_t{0}) return;
    const size_t first = Word(kTraversed, local & ~kBrickVoxelMask);
    for (size_t w = 0; w < kBrickWords; ++w) {
      if (std::atomic_ref<const uint64_t>(bits_[first + 2 * w]).load(std::memory_order_relaxed) !=
          ~uint64_t{0}) {
        return;
      }
    }
    std::atomic_ref<uint64_t>(marked_bricks_[local >> (kBrickVoxelShift + 6)])
        .fetch_or(BrickBit(local), std::memory_order_relaxed);
    MarkSuper(local >> kBrickVoxelShift);
  }
  // Marks the cube of bricks that `brick` lies in once its every brick is marked.
  void MarkSuper(uint32_t brick);
  uint32_t SuperIndex(int li, int lj, int k) const {
    return (static_cast<uint32_t>(lj >> kSuperShift) * super_cols_ +
            static_cast<uint32_t>(li >> kSuperShift)) *
               super_levels_ +
           static_cast<uint32_t>(k >> kSuperShift);
  }
  bool SuperMarked(int li, int lj, int k) const {
    const uint32_t super = SuperIndex(li, lj, k);
    return (std::atomic_ref<const uint64_t>(marked_supers_[super >> 6])
                    .load(std::memory_order_relaxed) >>
                (super & 63) &
            1) != 0;
  }
  static uint64_t BrickBit(uint32_t local) {
    return uint64_t{1} << (local >> kBrickVoxelShift & 63);
  }
  bool BrickMarked(uint32_t local) const {
    return (std::atomic_ref<const uint64_t>(marked_bricks_[local >> (kBrickVoxelShift + 6)])
                .load(std::memory_order_relaxed) &
            BrickBit(local)) != 0;
  }
  bool Get(size_t state, uint32_t local) const {
    return (std::atomic_ref<const uint64_t>(bits_[Word(state, local)])
                .load(std::memory_order_relaxed) &
            Bit(local)) != 0;
  }

  static constexpr int kBrickShift = 3;  // Local's bricks: 8 voxels a side
  static constexpr int kBrickMask = (1 << kBrickShift) - 1;
  static constexpr int kBrickVoxelShift = 3 * kBrickShift;
  static constexpr uint32_t kBrickVoxelMask = (uint32_t{1} << kBrickVoxelShift) - 1;
  static constexpr size_t kBrickWords = size_t{1} << (kBrickVoxelShift - 6);
  static constexpr int kSuperShift = 5;  // cubes of 4 × 4 × 4 bricks, marked as one

  // The DDA's state between two steps (Trace).
  struct Walk {
    int v[3], step[3];
    double next[3], delta[3];
    double t1;
  };
  template <bool kSkipMarked>
  void Run(const Walk& walk, bool skip, int saturated_run, SeenPlane* seen);

  friend class SeenPlane;
  double size_;
  int col0_, row0_, cols_, rows_, levels_;
  uint32_t brick_cols_, brick_levels_;
  std::vector<uint64_t> bits_;  // per 64 voxels: the full word, then the traversed one
  // A bit per brick, set once its every voxel is traversed, for the traces without a seen plane:
  // a few KiB that stay in the cache, so that a ray skips a brick without loading its lines.
  std::vector<uint64_t> marked_bricks_;
  uint32_t super_cols_, super_levels_;
  std::vector<uint64_t> marked_supers_;  // likewise, a bit per cube of 4 × 4 × 4 bricks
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
  const bool skip = v[0] == static_cast<int>(std::floor(e[0])) &&
                    v[1] == static_cast<int>(std::floor(e[1])) &&
                    v[2] == static_cast<int>(std::floor(e[2]));
  const Walk walk = {.v = {v[0], v[1], v[2]},
                     .step = {step[0], step[1], step[2]},
                     .next = {next[0], next[1], next[2]},
                     .delta = {delta[0], delta[1], delta[2]},
                     .t1 = t1};
  if (seen == nullptr) {
    Run<true>(walk, skip, saturated_run, seen);
  } else {
    Run<false>(walk, skip, saturated_run, seen);
  }
}

template <bool kSkipMarked>
inline __attribute__((always_inline)) void SubgridVoxels::Run(const Walk& walk, bool skip,
                                                              int saturated_run, SeenPlane* seen) {
  // In registers from here: the step's axis and position no longer wait on stores to an array.
  int vx = walk.v[0], vy = walk.v[1], vz = walk.v[2];
  const int sx = walk.step[0], sy = walk.step[1], sz = walk.step[2];
  double nx = walk.next[0], ny = walk.next[1], nz = walk.next[2];
  const double dx = walk.delta[0], dy = walk.delta[1], dz = walk.delta[2];
  const double t1 = walk.t1;
  int run = 0;  // voxels in a row that the batch's other rays had marked already
  while (true) {
    const uint32_t local = Local(vx, vy, vz);
    if constexpr (kSkipMarked) {
      if (BrickMarked(local)) {
        // To the first voxel past the marked cube of 2^shift voxels a side around this one
        // (clipped to the sub-grid), in the very state the steps one by one would leave the DDA
        // in: each axis's crossings are the same sums, the steps take them in increasing order,
        // and a tie goes to z, then y, then x. False once the ray ends inside or leaves.
        auto leave = [&](auto shift) __attribute__((always_inline)) {
          constexpr int kSide = 1 << decltype(shift)::value;
          auto crossings = [](int v, int s, int dim) {
            const int lo = v & -kSide;
            return s > 0 ? std::min(lo + kSide, dim) - v : v - lo + 1;
          };
          // xs[m]: the value of the (m+1)-th x crossing from here; likewise y and z.
          double xs[kSide + 1], ys[kSide + 1], zs[kSide + 1];
          xs[0] = nx;
          ys[0] = ny;
          zs[0] = nz;
          for (int m = 1; m <= kSide; ++m) {
            xs[m] = xs[m - 1] + dx;
            ys[m] = ys[m - 1] + dy;
            zs[m] = zs[m - 1] + dz;
          }
          const int kx = crossings(vx, sx, cols_), ky = crossings(vy, sy, rows_),
                    kz = crossings(vz, sz, levels_);
          const double ex = xs[kx - 1], ey = ys[ky - 1], ez = zs[kz - 1];
          // How many crossings of an axis come before `exit`; `ties` if those equal to it do.
          auto before = [](const double* crossing, double exit, bool ties) {
            int count = 0;
            for (int m = 0; m < kSide; ++m) {
              count += ties ? crossing[m] <= exit : crossing[m] < exit;
            }
            return count;
          };
          if (ex < ey && ex < ez) {
            if (ex >= t1) return false;
            const int my = before(ys, ex, true), mz = before(zs, ex, true);
            vx += kx * sx, vy += my * sy, vz += mz * sz;
            nx = xs[kx], ny = ys[my], nz = zs[mz];
            return static_cast<unsigned>(vx) < static_cast<unsigned>(cols_);
          }
          if (!(ex < ey) && ey < ez) {
            if (ey >= t1) return false;
            const int mx = before(xs, ey, false), mz = before(zs, ey, true);
            vx += mx * sx, vy += ky * sy, vz += mz * sz;
            nx = xs[mx], ny = ys[ky], nz = zs[mz];
            return static_cast<unsigned>(vy) < static_cast<unsigned>(rows_);
          }
          if (ez >= t1) return false;
          const int mx = before(xs, ez, false), my = before(ys, ez, false);
          vx += mx * sx, vy += my * sy, vz += kz * sz;
          nx = xs[mx], ny = ys[my], nz = zs[kz];
          return static_cast<unsigned>(vz) < static_cast<unsigned>(levels_);
        };
        if (!(SuperMarked(vx, vy, vz) ? leave(std::integral_constant<int, kSuperShift>())
                                      : leave(std::integral_constant<int, kBrickShift>()))) {
          return;
        }
        skip = false;
        continue;
      }
    }
    if (!skip) {
      if constexpr (kSkipMarked) {
        Traverse(local);
      } else {
        Set(kTraversed, local);
        if (full(local) || !seen->TestAndSet(local)) {
          run = 0;
        } else if (++run >= saturated_run) {
          // Towards its origin a scan's rays converge: once a ray runs through voxels its
          // neighbours have all marked already, the rest of its way is marked too.
          return;
        }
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
