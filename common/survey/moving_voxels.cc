#include "common/survey/moving_voxels.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

absl::Status Validate(const v1::MovingVoxels& moving) {
  if (moving.voxel_keys_size() != moving.scans_size()) {
    return absl::InvalidArgumentError(absl::StrCat("moving voxels: ", moving.voxel_keys_size(),
                                                   " voxel_keys but ", moving.scans_size(),
                                                   " scans"));
  }
  if (!(moving.voxel_size() > 0) || !std::isfinite(moving.voxel_size()) || moving.nx() <= 0 ||
      moving.ny() <= 0 || moving.nz() <= 0) {
    return absl::InvalidArgumentError(absl::StrCat("moving voxels: grid ", moving.nx(), " x ",
                                                   moving.ny(), " x ", moving.nz(), " of ",
                                                   moving.voxel_size(), " m is empty"));
  }
  return absl::OkStatus();
}

}  // namespace

std::string MovingVoxelsKey(absl::string_view survey_id) {
  return absl::StrCat(survey_id, "/moving");
}

absl::StatusOr<StoreWrite> MovingVoxelsWrite(absl::string_view survey_id,
                                             const v1::MovingVoxels& moving) {
  if (absl::Status s = Validate(moving); !s.ok()) return s;
  return StoreWrite{Family::kSurveys, MovingVoxelsKey(survey_id), moving.SerializeAsString(),
                    false};
}

absl::StatusOr<std::optional<v1::MovingVoxels>> ReadMovingVoxels(Store& store,
                                                                 absl::string_view survey_id) {
  absl::StatusOr<std::optional<std::string>> value =
      store.Get(Family::kSurveys, MovingVoxelsKey(survey_id));
  if (!value.ok()) return value.status();
  if (!value->has_value()) return std::nullopt;
  v1::MovingVoxels moving;
  if (!moving.ParseFromString(**value) || !Validate(moving).ok()) {
    return absl::DataLossError(
        absl::StrCat("survey ", survey_id, ": corrupt moving-objects record"));
  }
  return moving;
}

}  // namespace scanforge
