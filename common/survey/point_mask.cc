#include "common/survey/point_mask.h"

#include <cmath>

#include "common/survey/cleaning_records.h"
#include "common/survey/moving_voxels.h"

namespace scanforge {

PointMask PointMask::Create(std::vector<v1::CleaningRecord> history,
                            std::optional<v1::MovingVoxels> moving) {
  auto state = std::make_shared<State>();
  for (v1::CleaningRecord& record : CurrentCleanings(history)) {
    if (!record.undone()) state->current.push_back(std::move(record));
  }
  // Built after `current` is complete: regions keep pointers into it.
  for (const v1::CleaningRecord& record : state->current) state->regions.emplace_back(record);
  if (moving.has_value()) {
    const double size = moving->voxel_size();
    for (int n = 0; n < moving->voxel_keys_size(); ++n) {
      const uint64_t key = moving->voxel_keys(n);
      const uint64_t i = key % moving->nx();
      const uint64_t j = key / moving->nx() % moving->ny();
      const Eigen::Vector2d low(moving->origin_x() + i * size, moving->origin_y() + j * size);
      auto [entry, inserted] = state->moving.try_emplace(moving->scans(n));
      ScanVoxels& voxels = entry->second;
      if (inserted) {
        voxels.min = low;
        voxels.max = low;
      }
      voxels.keys.insert(key);
      voxels.min = voxels.min.cwiseMin(low);
      voxels.max = voxels.max.cwiseMax(low + Eigen::Vector2d::Constant(size));
    }
    moving->clear_voxel_keys();
    moving->clear_scans();
    state->grid = *std::move(moving);
  }
  PointMask mask;
  if (!state->regions.empty() || !state->moving.empty()) mask.state_ = std::move(state);
  return mask;
}

absl::StatusOr<PointMask> PointMask::Load(Store& store, absl::string_view survey_id) {
  absl::StatusOr<std::vector<v1::CleaningRecord>> history = ReadCleaningHistory(store, survey_id);
  if (!history.ok()) return history.status();
  absl::StatusOr<std::optional<v1::MovingVoxels>> moving = ReadMovingVoxels(store, survey_id);
  if (!moving.ok()) return moving.status();
  return Create(*std::move(history), *std::move(moving));
}

bool PointMask::MayExclude(uint32_t scan, const Eigen::Vector2d& min,
                           const Eigen::Vector2d& max) const {
  if (state_ == nullptr) return false;
  auto overlaps = [&](const Eigen::Vector2d& low, const Eigen::Vector2d& high) {
    return low.x() <= max.x() && high.x() >= min.x() && low.y() <= max.y() && high.y() >= min.y();
  };
  for (const CleaningRegion& region : state_->regions) {
    // A KEEP region by itself excludes nothing.
    if (!region.keep() && overlaps(region.min(), region.max())) return true;
  }
  auto voxels = state_->moving.find(scan);
  return voxels != state_->moving.end() && overlaps(voxels->second.min, voxels->second.max);
}

std::optional<uint64_t> PointMask::VoxelKey(double x, double y, double z) const {
  const v1::MovingVoxels& grid = state_->grid;
  const double size = grid.voxel_size();
  const double fi = std::floor((x - grid.origin_x()) / size);
  const double fj = std::floor((y - grid.origin_y()) / size);
  const double fk = std::floor((z - grid.origin_z()) / size);
  if (!(fi >= 0 && fj >= 0 && fk >= 0 && fi < grid.nx() && fj < grid.ny() && fk < grid.nz())) {
    return std::nullopt;
  }
  const auto i = static_cast<uint64_t>(fi), j = static_cast<uint64_t>(fj),
             k = static_cast<uint64_t>(fk);
  return (k * grid.ny() + j) * grid.nx() + i;
}

Exclusion PointMask::Classify(uint32_t scan, double x, double y, double z) const {
  if (state_ == nullptr) return Exclusion::kNone;
  for (auto region = state_->regions.rbegin(); region != state_->regions.rend(); ++region) {
    if (region->Holds(x, y, z)) return region->keep() ? Exclusion::kNone : Exclusion::kCleaned;
  }
  auto voxels = state_->moving.find(scan);
  if (voxels == state_->moving.end()) return Exclusion::kNone;
  const std::optional<uint64_t> key = VoxelKey(x, y, z);
  return key.has_value() && voxels->second.keys.contains(*key) ? Exclusion::kMoving
                                                               : Exclusion::kNone;
}

}  // namespace scanforge
