// `scanforge watch [JOB_ID...]`: follows jobs live until they finish, or every job event.
#include <cstdio>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "tools/cli/command.h"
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
  const std::vector<std::string> ids = ParseCommandLine(
      argc, argv,
      {.name = kCommand,
       .summary = "follows jobs live until they finish; without ids, prints every job event.",
       .usage = "[JOB_ID...]\n\nWith ids, exits 0 when every job SUCCEEDED, 1 otherwise.",
       .flag_files = {"tools/cli/watch_command.cc", "rpc/client_flags.cc"}});
  absl::StatusOr<Connection> connection = Connection::FromFlags();
  if (!connection.ok()) return Fail(kCommand, connection.status());
  if (ids.empty()) return WatchAll(*connection);
  return WatchUntilFinal(*connection, ids, kCommand) ? 0 : kExitFailure;
}

}  // namespace scanforge::cli
