// `scanforge fetch JOB_ID --out=DIR`: downloads a job's results; `--blob=ID --out=FILE`: one blob.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "tools/cli/blob_download.h"
#include "tools/cli/commands.h"
#include "tools/cli/connection.h"
#include "tools/cli/job_format.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "fetch";

// Result names come from the gateway; one that could leave --out is refused.
absl::Status CheckResultName(const std::string& name) {
  if (name.empty() || name == "." || absl::StrContains(name, "/") ||
      absl::StrContains(name, "..")) {
    return absl::InvalidArgumentError(
        absl::StrCat("refusing result name '", name, "': it could point outside --out"));
  }
  return absl::OkStatus();
}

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

int FetchResults(const Connection& connection, const std::string& job_id, const std::string& dir) {
  absl::StatusOr<v1::Job> job = GetJob(connection, job_id);
  if (!job.ok()) return Fail(kCommand, job.status());
  if (job->state() != v1::SUCCEEDED) {
    return Fail(kCommand, absl::FailedPreconditionError(
                              absl::StrCat("job ", job_id, " is ", StateName(job->state()),
                                           "; it has results once it SUCCEEDED")));
  }
  for (const v1::ResultRef& result : job->results()) {
    if (absl::Status s = CheckResultName(result.name()); !s.ok()) return Fail(kCommand, s);
  }
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return Fail(kCommand, absl::FailedPreconditionError(
                              absl::StrCat("cannot create ", dir, ": ", error.message())));
  }
  for (const v1::ResultRef& result : job->results()) {
    const std::string path = (std::filesystem::path(dir) / result.name()).string();
    absl::StatusOr<v1::BlobInfo> info = DownloadBlob(connection, result.blob_id(), path);
    if (!info.ok()) return Fail(kCommand, info.status());
    std::printf("%s\n", path.c_str());
  }
  if (job->results().empty()) std::fprintf(stderr, "job %s has no results\n", job_id.c_str());
  return 0;
}

}  // namespace

int RunFetchCommand(int argc, char** argv) {
  ConnectionFlags connection_flags;
  std::string out, blob;
  FlagSet flags({.name = "scanforge fetch",
                 .summary = "downloads a job's results, or one blob, verifying size and sha256.",
                 .usage = "JOB_ID --out=DIR | --blob=BLOB_ID --out=FILE",
                 .details = "Prints the path of each file written.",
                 .example = "scanforge fetch j0001 --out=deliverables/"});
  flags.Add("out", &out, "Directory (created if missing) for a job's results; a file for --blob.");
  flags.Add("blob", &blob, "Download this one blob instead of a job's results.");
  AddConnectionFlags(flags, &connection_flags);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  const std::vector<std::string>& args = line.args();
  if (out.empty()) return UsageError(kCommand, "--out is required");
  if (blob.empty() && args.size() != 1) return UsageError(kCommand, "one job id, or --blob");
  if (!blob.empty() && !args.empty()) return UsageError(kCommand, "--blob takes no job id");

  absl::StatusOr<Connection> connection = Connection::FromFlags(connection_flags);
  if (!connection.ok()) return Fail(kCommand, connection.status());
  if (blob.empty()) return FetchResults(*connection, args[0], out);
  absl::StatusOr<v1::BlobInfo> info = DownloadBlob(*connection, blob, out);
  if (!info.ok()) return Fail(kCommand, info.status());
  std::printf("%s\n", out.c_str());
  return 0;
}

}  // namespace scanforge::cli
