// `scanforge watch [JOB_ID...]`: follows jobs live until they finish, or every job event.
#include <cstdio>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "tools/cli/commands.h"
#include "tools/cli/connection.h"
#include "tools/cli/job_format.h"
#include "tools/cli/job_watcher.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "watch";

std::string EventLine(const v1::JobEvent& event) {
  const v1::Job& job = event.job();
  std::string line = absl::StrCat(
      absl::FormatTime("%H:%M:%S", absl::FromUnixMillis(event.time_ms()), absl::LocalTimeZone()),
      "  ", job.id(), "  ", job.kind(), "  ");
  if (IsFinal(job.state())) return absl::StrCat(line, OutcomeText(job));
  absl::StrAppend(&line, StateName(job.state()));
  if (const std::string progress = ProgressText(job.progress()); !progress.empty()) {
    absl::StrAppend(&line, "  ", progress);
  }
  if (!job.progress().message().empty()) absl::StrAppend(&line, ": ", job.progress().message());
  if (!job.waiting().empty()) absl::StrAppend(&line, "  waiting: ", job.waiting());
  return line;
}

// Every change of every job, one line each, until interrupted or the gateway ends the stream.
int WatchAll(const Connection& connection) {
  std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(connection.channel());
  grpc::ClientContext context;
  connection.PrepareStream(&context);
  std::unique_ptr<grpc::ClientReader<v1::JobEvent>> reader =
      stub->Watch(&context, v1::WatchJobsRequest());
  v1::JobEvent event;
  while (reader->Read(&event)) {
    std::printf("%s\n", EventLine(event).c_str());
    std::fflush(stdout);
  }
  absl::Status status = connection.Check(reader->Finish());
  if (status.ok()) status = absl::UnavailableError("the gateway ended the watch");
  return Fail(kCommand, status);
}

}  // namespace

int RunWatchCommand(int argc, char** argv) {
  ConnectionFlags connection_flags;
  FlagSet flags(
      {.name = "scanforge watch",
       .summary = "follows jobs live until they finish; without ids, prints every job event.",
       .usage = "[JOB_ID...]",
       .details = "With ids, exits 0 when every job SUCCEEDED, 1 otherwise.",
       .example = "scanforge watch j0001"});
  AddConnectionFlags(flags, &connection_flags);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  const std::vector<std::string>& ids = line.args();
  absl::StatusOr<Connection> connection = Connection::FromFlags(connection_flags);
  if (!connection.ok()) return Fail(kCommand, connection.status());
  if (ids.empty()) return WatchAll(*connection);
  return WatchUntilFinal(*connection, ids, kCommand) ? 0 : kExitFailure;
}

}  // namespace scanforge::cli
