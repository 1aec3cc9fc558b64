#include "services/collision/corridor_sources.h"

#include "absl/strings/str_format.h"
#include "common/util/parallel_for.h"
#include "services/collision/corridor_filter.h"

namespace scanforge {
namespace {

// Corridors are widened to this grid (m) so a path moved a little reuses its cached index.
constexpr double kCorridorQuantum = 1.0;

}  // namespace

std::shared_ptr<const CorridorIndex> CorridorCache::Find(const std::string& key) {
  absl::MutexLock lock(&mu_);
  auto it = entries_.find(key);
  if (it == entries_.end()) return nullptr;
  recency_.splice(recency_.begin(), recency_, it->second.recency);
  return it->second.index;
}

void CorridorCache::Insert(const std::string& key, std::shared_ptr<const CorridorIndex> index) {
  absl::MutexLock lock(&mu_);
  if (entries_.contains(key)) return;
  recency_.push_front(key);
  bytes_ += index->MemoryBytes();
  entries_[key] = {std::move(index), recency_.begin()};
  // The newest entry stays even when it alone is over the budget: its caller holds it anyway.
  while (bytes_ > max_bytes_ && recency_.size() > 1) {
    auto last = entries_.find(recency_.back());
    bytes_ -= last->second.index->MemoryBytes();
    entries_.erase(last);
    recency_.pop_back();
  }
}

size_t CorridorCache::bytes() const {
  absl::MutexLock lock(&mu_);
  return bytes_;
}

absl::StatusOr<std::shared_ptr<const CorridorIndex>> SurveyCorridors::Corridor(
    const CorridorBounds& requested) {
  const CorridorBounds bounds = requested.Quantized(kCorridorQuantum);
  const v1::SurveyRecord& record = survey_->record();
  const std::string key = absl::StrFormat(
      "%s/%s/%.3f,%.3f,%.3f,%.3f,%.3f,%.3f/%.4f/%.4f", record.id(), record.generation(),
      bounds.min.x(), bounds.min.y(), bounds.max.x(), bounds.max.y(), bounds.max_z,
      bounds.fallback_floor, options_.floor_margin, options_.index_cell);
  if (std::shared_ptr<const CorridorIndex> cached = cache_->Find(key)) return cached;

  const std::vector<TileCoord> tiles =
      survey_->TilesIn(bounds.min.x(), bounds.min.y(), bounds.max.x(), bounds.max.y());
  const CorridorFilter filter(*floor_, bounds, options_.floor_margin);
  Eigen::Vector3d lo, hi;
  filter.Box(&lo, &hi);
  // The grid is the corridor's, not its points': the index fills as the tiles are read.
  CorridorIndex::Builder builder(lo, hi, options_.index_cell, tiles.size());
  absl::Status read = ParallelFor(tiles.size(), options_.threads, [&](size_t t) {
    // The environment is positions alone: the attributes' frames are not decompressed.
    return survey_->ReadTile(
        tiles[t],
        [&](uint32_t, const PointBlock& block) {
          filter.Select(block, [&](const Eigen::Vector3d& p) { builder.Add(t, p); });
          return absl::OkStatus();
        },
        TileColumns::kCoordinates);
  });
  if (!read.ok()) return read;
  auto index = std::make_shared<const CorridorIndex>(builder.Finish(options_.threads));
  cache_->Insert(key, index);
  return index;
}

absl::StatusOr<std::shared_ptr<const CorridorIndex>> PointCloudCorridors::Corridor(
    const CorridorBounds& bounds) {
  std::vector<Eigen::Vector3d> points;
  CorridorFilter(*floor_, bounds, options_.floor_margin)
      .Select(*points_, [&](const Eigen::Vector3d& p) { points.push_back(p); });
  return std::make_shared<const CorridorIndex>(CorridorIndex::Build(points, options_.index_cell));
}

}  // namespace scanforge
