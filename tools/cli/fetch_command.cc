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
#include "tools/cli/job_results.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "fetch";

int FetchResults(const Connection& connection, const std::string& job_id, const std::string& dir) {
  absl::StatusOr<std::vector<std::string>> paths = FetchJobResults(connection, job_id, dir);
  if (!paths.ok()) return Fail(kCommand, paths.status());
  for (const std::string& path : *paths) std::printf("%s\n", path.c_str());
  if (paths->empty()) std::fprintf(stderr, "job %s has no results\n", job_id.c_str());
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
