#include "tools/cli/job_format.h"

#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace scanforge::cli {

bool IsFinal(v1::JobState state) {
  return state == v1::SUCCEEDED || state == v1::FAILED || state == v1::CANCELLED;
}

std::string StateName(v1::JobState state) { return v1::JobState_Name(state); }

std::string ProgressText(const v1::Progress& progress) {
  if (progress.stage().empty()) return "";
  const int percent = static_cast<int>(std::floor(progress.fraction() * 100));
  return absl::StrCat(progress.stage(), " ", percent, "%");
}

std::string AgeText(int64_t since_ms, int64_t now_ms) {
  const int64_t seconds = std::max<int64_t>(0, (now_ms - since_ms) / 1000);
  if (seconds < 60) return absl::StrCat(seconds, "s");
  if (seconds < 3600) return absl::StrCat(seconds / 60, "m");
  if (seconds < 86400) return absl::StrCat(seconds / 3600, "h");
  return absl::StrCat(seconds / 86400, "d");
}

std::string OutcomeText(const v1::Job& job) {
  switch (job.state()) {
    case v1::SUCCEEDED: {
      std::vector<std::string> names;
      for (const v1::ResultRef& result : job.results()) names.push_back(result.name());
      return names.empty() ? "SUCCEEDED (no results)"
                           : absl::StrCat("SUCCEEDED: ", absl::StrJoin(names, ", "));
    }
    case v1::FAILED:
      return absl::StrCat("FAILED: ", job.error());
    default:
      return StateName(job.state());
  }
}

absl::StatusOr<std::string> JobToJson(const v1::Job& job) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.preserve_proto_field_names = true;
  std::string json;
  // Params of a kind this binary has no message for cannot be rendered; say so by name.
  if (const auto status = google::protobuf::util::MessageToJsonString(job, &json, options);
      !status.ok()) {
    return absl::InternalError(absl::StrCat("cannot render job ", job.id(), " as JSON (params ",
                                            job.params().type_url(), "): ", status.ToString()));
  }
  return json;
}

}  // namespace scanforge::cli
