// `scanforge submit --kind=K [--params=JSON] ...`: queues a job and prints its id.
#include <cstdio>
#include <memory>

#include "absl/flags/flag.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "tools/cli/command.h"
#include "tools/cli/commands.h"
#include "tools/cli/connection.h"
#include "tools/cli/job_flags.h"
#include "tools/cli/job_params.h"
#include "tools/cli/job_watcher.h"

ABSL_FLAG(std::string, params, "",
          "Job params as JSON: the fields of the kind's params message (checksum: "
          "{\"blob_ids\": [...]}), or an Any with \"@type\".");
ABSL_FLAG(std::vector<std::string>, depends_on, {},
          "Comma-separated ids of jobs that must succeed before this one runs.");
ABSL_FLAG(std::string, idempotency_key, "",
          "Submitting again with the same key returns the first job instead of a new one.");
ABSL_FLAG(int32_t, priority, 0, "Higher runs first.");
ABSL_FLAG(bool, watch, false, "Then follow the job until it finishes, as `scanforge watch`.");

ABSL_FLAG(int32_t, max_attempts, 0, "Attempts before the job fails (0: the gateway's default).");

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "submit";

}  // namespace

int RunSubmitCommand(int argc, char** argv) {
  const std::vector<std::string> args = ParseCommandLine(
      argc, argv,
      {.name = kCommand,
       .summary = "submits a job and prints its id.",
       .usage = "--kind=KIND [--params=JSON] [--survey=ID] [--depends_on=ID,...]\n"
                "    [--idempotency_key=KEY] [--priority=N] [--max_attempts=N] [--watch]\n\n"
                "Example: scanforge submit --kind=checksum --params='{\"blob_ids\": [\"b...\"]}' "
                "--watch",
       .flag_files = {"tools/cli/submit_command.cc", "tools/cli/job_flags.cc",
                      "rpc/client_flags.cc"}});
  if (!args.empty()) return UsageError(kCommand, "takes no arguments; give the job as flags");
  v1::SubmitJobRequest request;
  request.set_kind(absl::GetFlag(FLAGS_kind));
  if (request.kind().empty()) return UsageError(kCommand, "--kind is required");
  if (const std::string json = absl::GetFlag(FLAGS_params); !json.empty()) {
    absl::StatusOr<google::protobuf::Any> params = ParamsFromJson(request.kind(), json);
    if (!params.ok()) return UsageError(kCommand, params.status().message());
    *request.mutable_params() = *std::move(params);
  }
  request.set_survey_id(absl::GetFlag(FLAGS_survey));
  for (const std::string& id : absl::GetFlag(FLAGS_depends_on)) request.add_depends_on(id);
  request.set_idempotency_key(absl::GetFlag(FLAGS_idempotency_key));
  request.set_priority(absl::GetFlag(FLAGS_priority));
  request.set_max_attempts(absl::GetFlag(FLAGS_max_attempts));
  if (request.max_attempts() < 0) return UsageError(kCommand, "--max_attempts: 0 or more");

  absl::StatusOr<Connection> connection = Connection::FromFlags();
  if (!connection.ok()) return Fail(kCommand, connection.status());
  std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(connection->channel());
  grpc::ClientContext context;
  connection->PrepareUnary(&context);
  v1::SubmitJobResponse response;
  if (absl::Status s = connection->Check(stub->Submit(&context, request, &response)); !s.ok()) {
    return Fail(kCommand, s);
  }
  std::printf("%s\n", response.job().id().c_str());
  std::fflush(stdout);
  if (response.deduplicated()) std::fprintf(stderr, "(existing job: same idempotency key)\n");
  if (!absl::GetFlag(FLAGS_watch)) return 0;
  return WatchUntilFinal(*connection, {response.job().id()}, kCommand) ? 0 : kExitFailure;
}

}  // namespace scanforge::cli
