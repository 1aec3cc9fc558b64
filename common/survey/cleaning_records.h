#ifndef SCANFORGE_COMMON_SURVEY_CLEANING_RECORDS_H_
#define SCANFORGE_COMMON_SURVEY_CLEANING_RECORDS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/store/store.h"
#include "scanforge/v1/survey_edit.pb.h"

namespace scanforge {

// The most vertices a cleaning polygon may have: the self-intersection check is quadratic.
inline constexpr int kMaxCleaningVertices = 1000;

// Cleaning records live in the surveys family beside the survey record, one key per version:
//   <survey>/cleaning/<version as big-endian uint64>
// so a prefix scan yields a survey's history in version order.
std::string CleaningKeyPrefix(absl::string_view survey_id);
std::string CleaningKey(absl::string_view survey_id, int64_t version);

// INVALID_ARGUMENT naming the field: fewer than 3 or more than kMaxCleaningVertices vertices, a
// coordinate that is not finite, two consecutive vertices that coincide, edges that cross or
// touch, no area, z_min > z_max.
absl::Status ValidateCleaningRegion(const v1::CleaningRecord& record);

// Every version of the survey's cleanings, in version order.
absl::StatusOr<std::vector<v1::CleaningRecord>> ReadCleaningHistory(Store& store,
                                                                    absl::string_view survey_id);

// Each cleaning's newest version, in the order the cleanings were created.
std::vector<v1::CleaningRecord> CurrentCleanings(const std::vector<v1::CleaningRecord>& history);

// The write that stores `record` under its version.
StoreWrite CleaningWrite(absl::string_view survey_id, const v1::CleaningRecord& record);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_CLEANING_RECORDS_H_
