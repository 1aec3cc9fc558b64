#ifndef SCANFORGE_COMMON_SURVEY_CLEANING_COUNT_H_
#define SCANFORGE_COMMON_SURVEY_CLEANING_COUNT_H_

#include <vector>

#include "absl/status/statusor.h"
#include "common/store/store.h"
#include "scanforge/v1/survey_edit.pb.h"

namespace scanforge {

// How `added` (a new cleaning, or a new version of one) changes the survey `survey_id` whose
// cleaning history is `history`: the points in its region and those whose exclusion it changes.
// Reads only the tiles under its polygon.
absl::StatusOr<v1::CleaningCount> CountCleaningChange(
    Store& store, absl::string_view survey_id, const std::vector<v1::CleaningRecord>& history,
    const v1::CleaningRecord& added);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_CLEANING_COUNT_H_
