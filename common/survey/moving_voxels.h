#ifndef SCANFORGE_COMMON_SURVEY_MOVING_VOXELS_H_
#define SCANFORGE_COMMON_SURVEY_MOVING_VOXELS_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/store/store.h"
#include "scanforge/v1/survey_edit.pb.h"

namespace scanforge {

// The survey's moving-objects record: one key in the surveys family, <survey>/moving, replaced
// by each floor plan job that detects moving objects.
std::string MovingVoxelsKey(absl::string_view survey_id);

// The write that makes `moving` the survey's record; commit it with the job's results so a
// failed job leaves the previous record in force. INVALID_ARGUMENT when voxel_keys and scans
// differ in length or the grid is empty, so a bad record is never stored.
absl::StatusOr<StoreWrite> MovingVoxelsWrite(absl::string_view survey_id,
                                             const v1::MovingVoxels& moving);

// The survey's record; none when no floor plan job has written one.
absl::StatusOr<std::optional<v1::MovingVoxels>> ReadMovingVoxels(Store& store,
                                                                 absl::string_view survey_id);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_MOVING_VOXELS_H_
