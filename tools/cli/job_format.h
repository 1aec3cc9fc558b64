#ifndef SCANFORGE_TOOLS_CLI_JOB_FORMAT_H_
#define SCANFORGE_TOOLS_CLI_JOB_FORMAT_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "scanforge/v1/jobs.pb.h"

namespace scanforge::cli {

// SUCCEEDED, FAILED or CANCELLED: the job will not change again.
bool IsFinal(v1::JobState state);

// "QUEUED", "RUNNING", ...
std::string StateName(v1::JobState state);

// The stage and percentage, e.g. "read 42%"; empty before the first progress report.
std::string ProgressText(const v1::Progress& progress);

// How long ago `since_ms` was, in the largest whole unit: "12s", "5m", "3h", "2d".
std::string AgeText(int64_t since_ms, int64_t now_ms);

// What became of a finished job: its results, its error, or that it was cancelled.
std::string OutcomeText(const v1::Job& job);

// The job as indented JSON with the .proto field names; params carry their "@type".
absl::StatusOr<std::string> JobToJson(const v1::Job& job);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_JOB_FORMAT_H_
