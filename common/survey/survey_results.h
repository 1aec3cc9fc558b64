#ifndef SCANFORGE_COMMON_SURVEY_SURVEY_RESULTS_H_
#define SCANFORGE_COMMON_SURVEY_SURVEY_RESULTS_H_

#include <map>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/store/store.h"

namespace scanforge {

// The deliverables of one job of a survey, by file name.
struct JobResults {
  std::string job_id;
  std::map<std::string, std::string> blob_ids;  // result name -> blob id
};

// The results of the newest successful job of `kind` on `survey_id` (the records the gateway
// writes with a job's SUCCEEDED state); none when the survey has none of that kind.
absl::StatusOr<std::optional<JobResults>> NewestJobResults(Store& store,
                                                           absl::string_view survey_id,
                                                           absl::string_view kind);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_SURVEY_RESULTS_H_
