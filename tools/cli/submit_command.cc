// `scanforge submit --kind=K [--params=JSON] ...`: queues a job and prints its id.
#include <cstdio>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "services/all_services.h"
#include "services/job_params.h"
#include "tools/cli/commands.h"
#include "tools/cli/connection.h"
#include "tools/cli/job_watcher.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "submit";

}  // namespace

int RunSubmitCommand(int argc, char** argv) {
  ConnectionFlags connection_flags;
  std::string kind, params_json, survey, idempotency_key;
  std::vector<std::string> depends_on;
  int32_t priority = 0, max_attempts = 0;
  bool watch = false, queue_unserved = false;
  FlagSet flags(
      {.name = "scanforge submit",
       .summary = "submits a job and prints its id.",
       .usage = "--kind=KIND [--params=JSON] [--survey=ID] [--depends_on=ID,...] "
                "[--idempotency_key=KEY]\n    [--priority=N] [--max_attempts=N] [--watch] "
                "[--queue_unserved]",
       .details = absl::StrCat("Kinds: ", absl::StrJoin(AllServices().kinds(), ", "),
                               "; `scanforge <service> --help` lists a kind's params as flags."),
       .example = "scanforge submit --kind=ground --params='{\"survey_id\": \"s...\"}' --watch"});
  flags.Add("kind", &kind, "Job kind (required).");
  flags.Add("params", &params_json,
            "Job params as JSON: the fields of the kind's params message (ground: "
            "{\"survey_id\": ...}), or an Any with \"@type\".");
  flags.Add("survey", &survey, "Survey the job is about (for listings).");
  flags.Add("depends_on", &depends_on, "Ids of jobs that must succeed before this one runs.");
  flags.Add("idempotency_key", &idempotency_key,
            "Submitting again with the same key returns the first job instead of a new one.");
  flags.Add("priority", &priority, "Higher runs first.");
  flags.Add("max_attempts", &max_attempts,
            "Attempts before the job fails (0: the gateway's default).");
  flags.Add("watch", &watch, "Then follow the job until it finishes, as `scanforge watch`.");
  flags.Add("queue_unserved", &queue_unserved,
            "Queue the job even if no worker serves its kind now (it waits for one).");
  AddConnectionFlags(flags, &connection_flags);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (!line.args().empty()) {
    return UsageError(kCommand, "takes no arguments; give the job as flags");
  }
  if (kind.empty()) return UsageError(kCommand, "--kind is required");
  if (max_attempts < 0) return UsageError(kCommand, "--max_attempts: 0 or more");
  v1::SubmitJobRequest request;
  request.set_kind(kind);
  if (!params_json.empty()) {
    absl::StatusOr<google::protobuf::Any> params = ParamsFromJson(kind, params_json);
    if (!params.ok()) return UsageError(kCommand, params.status().message());
    *request.mutable_params() = *std::move(params);
  }
  request.set_survey_id(survey);
  for (const std::string& id : depends_on) request.add_depends_on(id);
  request.set_idempotency_key(idempotency_key);
  request.set_priority(priority);
  request.set_max_attempts(max_attempts);
  request.set_queue_unserved(queue_unserved);

  absl::StatusOr<Connection> connection = Connection::FromFlags(connection_flags);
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
  if (!watch) return 0;
  return WatchUntilFinal(*connection, {response.job().id()}, kCommand) ? 0 : kExitFailure;
}

}  // namespace scanforge::cli
