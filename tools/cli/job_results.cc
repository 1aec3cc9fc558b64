#include "tools/cli/job_results.h"

#include <filesystem>
#include <memory>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "tools/cli/blob_download.h"
#include "tools/cli/job_format.h"

namespace scanforge::cli {
namespace {

// Result names come from the gateway; one that could leave --out is refused.
absl::Status CheckResultName(const std::string& name) {
  if (name.empty() || name == "." || absl::StrContains(name, "/") ||
      absl::StrContains(name, "..")) {
    return absl::InvalidArgumentError(
        absl::StrCat("refusing result name '", name, "': it could point outside --out"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<v1::Job> GetJob(const Connection& connection, const std::string& id) {
  std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(connection.channel());
  grpc::ClientContext context;
  connection.PrepareUnary(&context);
  v1::GetJobRequest request;
  request.set_id(id);
  v1::Job job;
  if (absl::Status s = connection.Check(stub->Get(&context, request, &job)); !s.ok()) return s;
  return job;
}

absl::StatusOr<std::vector<std::string>> FetchJobResults(const Connection& connection,
                                                         const std::string& job_id,
                                                         const std::string& dir) {
  absl::StatusOr<v1::Job> job = GetJob(connection, job_id);
  if (!job.ok()) return job.status();
  if (job->state() != v1::SUCCEEDED) {
    return absl::FailedPreconditionError(absl::StrCat(
        "job ", job_id, " is ", StateName(job->state()), "; it has results once it SUCCEEDED"));
  }
  for (const v1::ResultRef& result : job->results()) {
    if (absl::Status s = CheckResultName(result.name()); !s.ok()) return s;
  }
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot create ", dir, ": ", error.message()));
  }
  std::vector<std::string> paths;
  for (const v1::ResultRef& result : job->results()) {
    const std::string path = (std::filesystem::path(dir) / result.name()).string();
    absl::StatusOr<v1::BlobInfo> info = DownloadBlob(connection, result.blob_id(), path);
    if (!info.ok()) return info.status();
    paths.push_back(path);
  }
  return paths;
}

}  // namespace scanforge::cli
