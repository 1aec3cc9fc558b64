#include "common/survey/cleaning_count.h"

#include "common/survey/cleaning_region.h"
#include "common/survey/moving_voxels.h"
#include "common/survey/point_mask.h"
#include "common/survey/survey_reader.h"

namespace scanforge {

absl::StatusOr<v1::CleaningCount> CountCleaningChange(
    Store& store, absl::string_view survey_id, const std::vector<v1::CleaningRecord>& history,
    const v1::CleaningRecord& added) {
  absl::StatusOr<SurveyReader> survey =
      SurveyReader::Open(&store, survey_id, {.keep_cleaned = true, .keep_moving = true});
  if (!survey.ok()) return survey.status();
  absl::StatusOr<std::optional<v1::MovingVoxels>> moving = ReadMovingVoxels(store, survey_id);
  if (!moving.ok()) return moving.status();
  std::vector<v1::CleaningRecord> after = history;
  after.push_back(added);
  const PointMask& before_mask = survey->mask();
  const PointMask after_mask = PointMask::Create(std::move(after), *std::move(moving));
  const CleaningRegion region(added);
  v1::CleaningCount count;
  for (const TileCoord& tile :
       survey->TilesIn(region.min().x(), region.min().y(), region.max().x(), region.max().y())) {
    absl::Status read = survey->ReadTile(tile, [&](uint32_t scan, const PointBlock& points) {
      for (size_t i = 0; i < points.size(); ++i) {
        const double x = points.x[i], y = points.y[i], z = points.z[i];
        // Only points in the region's box can change: the rest are not classified at all.
        if (x < region.min().x() || x > region.max().x() || y < region.min().y() ||
            y > region.max().y()) {
          continue;
        }
        if (region.Holds(x, y, z)) count.set_points_inside(count.points_inside() + 1);
        const bool was = before_mask.Classify(scan, x, y, z) != Exclusion::kNone;
        const bool is = after_mask.Classify(scan, x, y, z) != Exclusion::kNone;
        if (was != is) count.set_points_changed(count.points_changed() + 1);
      }
      return absl::OkStatus();
    });
    if (!read.ok()) return read;
  }
  return count;
}

}  // namespace scanforge
