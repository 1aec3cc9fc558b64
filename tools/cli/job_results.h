#ifndef SCANFORGE_TOOLS_CLI_JOB_RESULTS_H_
#define SCANFORGE_TOOLS_CLI_JOB_RESULTS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "scanforge/v1/jobs.pb.h"
#include "tools/cli/connection.h"

namespace scanforge::cli {

absl::StatusOr<v1::Job> GetJob(const Connection& connection, const std::string& id);

// Downloads the results of a SUCCEEDED job into `dir` (created if missing), each verified
// against its size and SHA-256; returns the files' paths. FAILED_PRECONDITION for a job that
// did not succeed; a result name that could leave `dir` is refused.
absl::StatusOr<std::vector<std::string>> FetchJobResults(const Connection& connection,
                                                         const std::string& job_id,
                                                         const std::string& dir);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_JOB_RESULTS_H_
