#include "services/collision/corridor_index.h"

#include "common/util/parallel_for.h"

namespace scanforge {
namespace {

// Cells per bucket (a power of two): the points of one bucket are moved to their cells within a
// span of the output that stays in cache, where scattering each point straight to its cell would
// miss the cache (and the TLB) on nearly every point.
int BucketShift(int64_t cells) {
  constexpr int kBucketsLog2 = 10;
  int bits = 0;
  while ((int64_t{1} << bits) < cells) ++bits;
  return std::max(0, bits - kBucketsLog2);
}

// Chunks taken from the heap at once by a part.
constexpr size_t kSlabChunks = 64;

}  // namespace

CorridorIndex CorridorIndex::Grid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell,
                                  int64_t max_cells) {
  CorridorIndex index;
  const Eigen::Vector3d span = (hi - lo).cwiseMax(0.0);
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
  return index;
}

CorridorIndex CorridorIndex::Build(const std::vector<Eigen::Vector3d>& points, double cell,
                                   int64_t max_cells) {
  if (points.empty()) return CorridorIndex();
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Builder builder(lo, hi, cell, 1, max_cells);
  for (const Eigen::Vector3d& p : points) builder.Add(0, p);
  return builder.Finish(1);
}

CorridorIndex::Builder::Builder(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell,
                                size_t parts, int64_t max_cells)
    : index_(Grid(lo, hi, cell, max_cells)),
      shift_(BucketShift(index_.cells())),
      buckets_(((static_cast<size_t>(index_.cells()) - 1) >> shift_) + 1),
      parts_(parts) {
  for (Part& part : parts_) {
    part.fills.resize(buckets_);
    part.chunks.resize(buckets_);
  }
}

CorridorIndex::Builder::~Builder() = default;

void CorridorIndex::Builder::NewChunk(Part& part, uint32_t bucket) {
  if (part.slab_left == 0) {
    // Left uninitialised: only the pages points are written to are ever touched.
    part.slabs.emplace_back(new Chunk[kSlabChunks]);
    part.slab_left = kSlabChunks;
  }
  Chunk* chunk = &part.slabs.back()[kSlabChunks - part.slab_left--];
  part.chunks[bucket].push_back(chunk);
  part.fills[bucket] = {chunk, kChunkPoints};
}

CorridorIndex CorridorIndex::Builder::Finish(int threads) {
  // How many points each part holds in each bucket, and where each bucket begins.
  const auto held = [&](const Part& part, size_t bucket, size_t chunk) {
    const std::vector<Chunk*>& chunks = part.chunks[bucket];
    return chunk + 1 < chunks.size() ? kChunkPoints : kChunkPoints - part.fills[bucket].left;
  };
  std::vector<uint32_t> bucket_start(buckets_ + 1, 0);
  size_t count = 0;
  for (size_t b = 0; b < buckets_; ++b) {
    bucket_start[b] = static_cast<uint32_t>(count);
    for (const Part& part : parts_) {
      for (size_t c = 0; c < part.chunks[b].size(); ++c) count += held(part, b, c);
    }
  }
  bucket_start[buckets_] = static_cast<uint32_t>(count);
  CorridorIndex index = std::move(index_);
  if (count == 0) return CorridorIndex();

  const size_t cells = static_cast<size_t>(index.cells());
  index.start_.resize(cells + 1);
  index.points_.resize(count);
  // Nothing below fails: the loop's statuses are all OK.
  ParallelFor(buckets_, threads, [&](size_t b) {
    // Each bucket writes the starts of its own cells only; its points are read twice, the
    // second time from cache.
    const size_t first_cell = b << shift_, end_cell = std::min(cells, (b + 1) << shift_);
    std::vector<uint32_t> next(end_cell - first_cell, 0);
    const auto each = [&](auto&& visit) {
      for (const Part& part : parts_) {
        for (size_t c = 0; c < part.chunks[b].size(); ++c) {
          const Chunk& chunk = *part.chunks[b][c];
          for (size_t i = 0, n = held(part, b, c); i < n; ++i) {
            visit(chunk.points[i], chunk.cells[i] - first_cell);
          }
        }
      }
    };
    each([&](const Eigen::Vector3d&, size_t cell) { ++next[cell]; });
    uint32_t cell_start = bucket_start[b];
    for (size_t c = first_cell; c < end_cell; ++c) {
      const uint32_t n = next[c - first_cell];
      index.start_[c] = next[c - first_cell] = cell_start;
      cell_start += n;
    }
    each([&](const Eigen::Vector3d& p, size_t cell) { index.points_[next[cell]++] = p; });
    return absl::OkStatus();
  }).IgnoreError();
  index.start_[cells] = static_cast<uint32_t>(count);
  parts_.clear();
  index.CountBlocks();
  return index;
}

void CorridorIndex::CountBlocks() {
  const int blocks_y = (ny_ + kBlockRows - 1) >> kBlockShift;
  const int blocks_z = (nz_ + kBlockRows - 1) >> kBlockShift;
  block_start_.assign(static_cast<size_t>(blocks_y) * blocks_z * (nx_ + 1), 0);
  for (int z = 0; z < nz_; ++z) {
    for (int y = 0; y < ny_; ++y) {
      uint32_t* block = &block_start_[BlockRow(y, z)];
      const uint32_t* row = &start_[(static_cast<size_t>(z) * ny_ + y) * nx_];
      for (int x = 0; x < nx_; ++x) block[x + 1] += row[x + 1] - row[0];
    }
  }
}

}  // namespace scanforge
