#include "common/survey/survey_results.h"

#include "absl/strings/str_cat.h"
#include "scanforge/v1/data.pb.h"

namespace scanforge {

absl::StatusOr<std::optional<JobResults>> NewestJobResults(Store& store,
                                                           absl::string_view survey_id,
                                                           absl::string_view kind) {
  // Result records are keyed s/<survey>/<job>/<name>, job ids sort by creation: the last job of
  // the kind seen in key order is the newest.
  const std::string prefix = absl::StrCat("s/", survey_id, "/");
  JobResults newest;
  absl::Status parse;
  absl::Status scan = store.Scan(
      Family::kResults, prefix, PrefixEnd(prefix), [&](absl::string_view, absl::string_view value) {
        v1::SurveyResult record;
        if (!record.ParseFromArray(value.data(), static_cast<int>(value.size()))) {
          parse =
              absl::DataLossError(absl::StrCat("survey ", survey_id, ": corrupt result record"));
          return false;
        }
        if (record.kind() != kind) return true;
        if (record.job_id() != newest.job_id) {
          newest.job_id = record.job_id();
          newest.blob_ids.clear();
        }
        newest.blob_ids[record.name()] = record.blob_id();
        return true;
      });
  if (!scan.ok()) return scan;
  if (!parse.ok()) return parse;
  if (newest.job_id.empty()) return std::nullopt;
  return newest;
}

}  // namespace scanforge
