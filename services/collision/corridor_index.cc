#include "services/collision/corridor_index.h"

#include <limits>
#include <numeric>

#include "common/util/parallel_for.h"

namespace scanforge {
namespace {

// Cells per bucket of the first move (a power of two): the points of one bucket are moved to
// their cells within a span of the output that stays in cache, where scattering each point
// straight to its cell would miss the cache (and the TLB) on nearly every point.
int BucketShift(int64_t cells) {
  constexpr int kBucketsLog2 = 10;
  int bits = 0;
  while ((int64_t{1} << bits) < cells) ++bits;
  return std::max(0, bits - kBucketsLog2);
}

}  // namespace

CorridorIndex CorridorIndex::Build(std::vector<Eigen::Vector3d> points, double cell,
                                   int64_t max_cells) {
  std::vector<std::vector<Eigen::Vector3d>> parts;
  parts.push_back(std::move(points));
  return Build(std::move(parts), cell, 1, max_cells);
}

CorridorIndex CorridorIndex::Build(std::vector<std::vector<Eigen::Vector3d>> parts, double cell,
                                   int threads, int64_t max_cells) {
  CorridorIndex index;
  const size_t count = std::accumulate(parts.begin(), parts.end(), size_t{0},
                                       [](size_t n, const auto& part) { return n + part.size(); });
  if (count == 0) return index;
  // Nothing below fails: the loops' statuses are all OK.
  const auto parallel = [&](size_t n, auto&& fn) {
    ParallelFor(n, threads, [&](size_t i) {
      fn(i);
      return absl::OkStatus();
    }).IgnoreError();
  };
  std::vector<Eigen::Vector3d> part_lo(parts.size()), part_hi(parts.size());
  parallel(parts.size(), [&](size_t p) {
    part_lo[p] = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    part_hi[p] = -part_lo[p];
    for (const Eigen::Vector3d& q : parts[p]) {
      part_lo[p] = part_lo[p].cwiseMin(q);
      part_hi[p] = part_hi[p].cwiseMax(q);
    }
  });
  Eigen::Vector3d lo = part_lo[0], hi = part_hi[0];
  for (size_t p = 1; p < parts.size(); ++p) {
    lo = lo.cwiseMin(part_lo[p]);
    hi = hi.cwiseMax(part_hi[p]);
  }
  const Eigen::Vector3d span = hi - lo;
  for (;; cell *= 1.25) {
    const Eigen::Vector3d n = (span / cell).array().floor() + 1;
    if (n.prod() <= static_cast<double>(max_cells)) {
      index.nx_ = static_cast<int>(n.x());
      index.ny_ = static_cast<int>(n.y());
      index.nz_ = static_cast<int>(n.z());
      break;
    }
  }
  index.origin_ = lo;
  index.cell_ = cell;
  index.inverse_cell_ = 1 / cell;
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = ((p - lo) * index.inverse_cell_).array().floor();
    const int x = std::min(static_cast<int>(c.x()), index.nx_ - 1);
    const int y = std::min(static_cast<int>(c.y()), index.ny_ - 1);
    const int z = std::min(static_cast<int>(c.z()), index.nz_ - 1);
    return static_cast<uint32_t>((static_cast<size_t>(z) * index.ny_ + y) * index.nx_ + x);
  };

  // A counting sort in two moves: first by bucket (cells >> shift: few enough output streams
  // to stay in cache), each part to its own slots of each bucket, then within each bucket by
  // cell. Both moves keep the parts' order, so the result does not depend on the threads.
  const size_t cells = static_cast<size_t>(index.cells());
  const int shift = BucketShift(index.cells());
  const size_t buckets = ((cells - 1) >> shift) + 1;
  std::vector<std::vector<uint32_t>> cell_ids(parts.size());
  std::vector<std::vector<uint32_t>> part_buckets(parts.size(), std::vector<uint32_t>(buckets));
  parallel(parts.size(), [&](size_t p) {
    cell_ids[p].resize(parts[p].size());
    for (size_t i = 0; i < parts[p].size(); ++i) {
      cell_ids[p][i] = cell_of(parts[p][i]);
      ++part_buckets[p][cell_ids[p][i] >> shift];
    }
  });
  // Where each part's points of each bucket begin; bucket_start: where each bucket does.
  std::vector<uint32_t> bucket_start(buckets + 1, 0);
  uint32_t at = 0;
  for (size_t b = 0; b < buckets; ++b) {
    bucket_start[b] = at;
    for (size_t p = 0; p < parts.size(); ++p) {
      const uint32_t n = part_buckets[p][b];
      part_buckets[p][b] = at;
      at += n;
    }
  }
  bucket_start[buckets] = at;
  std::vector<Eigen::Vector3d> by_bucket(count);
  std::vector<uint32_t> bucket_ids(count);
  parallel(parts.size(), [&](size_t p) {
    std::vector<uint32_t>& next = part_buckets[p];
    for (size_t i = 0; i < parts[p].size(); ++i) {
      const uint32_t to = next[cell_ids[p][i] >> shift]++;
      by_bucket[to] = parts[p][i];
      bucket_ids[to] = cell_ids[p][i];
    }
    // The first part's storage holds the result when it can (a single part always can).
    if (p > 0 || parts[p].capacity() < count) std::vector<Eigen::Vector3d>().swap(parts[p]);
    std::vector<uint32_t>().swap(cell_ids[p]);
  });

  index.start_.assign(cells + 1, 0);
  index.points_ = std::move(parts[0]);
  index.points_.resize(count);
  parallel(buckets, [&](size_t b) {
    // Each bucket writes the starts of its own cells only.
    const size_t first_cell = b << shift, end_cell = std::min(cells, (b + 1) << shift);
    std::vector<uint32_t> next(end_cell - first_cell, 0);
    for (uint32_t i = bucket_start[b]; i < bucket_start[b + 1]; ++i) {
      ++next[bucket_ids[i] - first_cell];
    }
    uint32_t cell_start = bucket_start[b];
    for (size_t c = first_cell; c < end_cell; ++c) {
      const uint32_t n = next[c - first_cell];
      index.start_[c] = next[c - first_cell] = cell_start;
      cell_start += n;
    }
    for (uint32_t i = bucket_start[b]; i < bucket_start[b + 1]; ++i) {
      index.points_[next[bucket_ids[i] - first_cell]++] = by_bucket[i];
    }
  });
  index.start_[cells] = static_cast<uint32_t>(count);
  return index;
}

}  // namespace scanforge
