// `scanforge cancel JOB_ID...`: cancels jobs and prints the state each one is left in.
#include <cstdio>
#include <memory>

#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "tools/cli/commands.h"
#include "tools/cli/connection.h"
#include "tools/cli/job_format.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "cancel";

// A running job stops at its next check, so it may still be RUNNING when the call returns.
std::string StateAfterCancel(const v1::Job& job) {
  if (job.state() == v1::RUNNING && job.cancel_requested()) return "RUNNING (cancel requested)";
  return StateName(job.state());
}

}  // namespace

int RunCancelCommand(int argc, char** argv) {
  ConnectionFlags connection_flags;
  FlagSet flags({.name = "scanforge cancel",
                 .summary = "cancels jobs and prints `<job_id>\\t<state>` for each.",
                 .usage = "JOB_ID...",
                 .example = "scanforge cancel j0001 j0002"});
  AddConnectionFlags(flags, &connection_flags);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  const std::vector<std::string>& ids = line.args();
  if (ids.empty()) return UsageError(kCommand, "no job ids given");
  absl::StatusOr<Connection> connection = Connection::FromFlags(connection_flags);
  if (!connection.ok()) return Fail(kCommand, connection.status());
  std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(connection->channel());
  int exit_code = 0;
  // Every id is tried, so one bad id does not leave the others running.
  for (const std::string& id : ids) {
    grpc::ClientContext context;
    connection->PrepareUnary(&context);
    v1::CancelJobRequest request;
    request.set_id(id);
    v1::Job job;
    if (absl::Status s = connection->Check(stub->Cancel(&context, request, &job)); !s.ok()) {
      exit_code = Fail(kCommand, s);
      continue;
    }
    std::printf("%s\t%s\n", id.c_str(), StateAfterCancel(job).c_str());
  }
  return exit_code;
}

}  // namespace scanforge::cli
