#include "services/collision/corridor_index.h"

#include <limits>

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
  CorridorIndex index;
  if (points.empty()) return index;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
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
  const size_t cells = static_cast<size_t>(index.cells());
  index.start_.assign(cells + 1, 0);
  std::vector<uint32_t> cell_ids(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    cell_ids[i] = cell_of(points[i]);
    ++index.start_[cell_ids[i] + 1];
  }
  for (size_t c = 1; c < index.start_.size(); ++c) index.start_[c] += index.start_[c - 1];

  // A counting sort in two moves: first by bucket (cells >> shift: few enough output streams
  // to stay in cache), then within each bucket by cell. A bucket's points end where its cells
  // begin, so both moves take their offsets from start_.
  const int shift = BucketShift(index.cells());
  const size_t buckets = ((cells - 1) >> shift) + 1;
  std::vector<uint32_t> next(buckets);
  for (size_t b = 0; b < buckets; ++b) next[b] = index.start_[b << shift];
  std::vector<Eigen::Vector3d> by_bucket(points.size());
  std::vector<uint32_t> bucket_ids(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const uint32_t at = next[cell_ids[i] >> shift]++;
    by_bucket[at] = points[i];
    bucket_ids[at] = cell_ids[i];
  }
  std::vector<uint32_t>().swap(cell_ids);
  next.assign(index.start_.begin(), index.start_.end() - 1);
  // The input's storage holds the result.
  for (size_t i = 0; i < by_bucket.size(); ++i) points[next[bucket_ids[i]]++] = by_bucket[i];
  index.points_ = std::move(points);
  return index;
}

}  // namespace scanforge
