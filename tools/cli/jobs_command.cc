// `scanforge jobs [JOB_ID]`: a table of jobs, newest first, or one job in full as JSON.
#include <cstdio>
#include <memory>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/time/clock.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "tools/cli/commands.h"
#include "tools/cli/connection.h"
#include "tools/cli/job_format.h"
#include "tools/cli/job_results.h"
#include "tools/cli/table.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "jobs";
constexpr size_t kErrorWidth = 48;
constexpr int kMaxPageSize = 1000;

absl::StatusOr<std::vector<v1::JobState>> ParseStates(const std::string& list) {
  std::vector<v1::JobState> states;
  for (absl::string_view name : absl::StrSplit(list, ',', absl::SkipWhitespace())) {
    v1::JobState state;
    if (!v1::JobState_Parse(absl::AsciiStrToUpper(absl::StripAsciiWhitespace(name)), &state) ||
        state == v1::JOB_STATE_UNSPECIFIED) {
      return absl::InvalidArgumentError(
          absl::StrCat("--state: unknown state '", std::string(name),
                       "' (one of QUEUED, RUNNING, SUCCEEDED, FAILED, CANCELLED)"));
    }
    states.push_back(state);
  }
  return states;
}

std::string Truncate(const std::string& text, size_t width) {
  std::string line = text.substr(0, text.find('\n'));
  if (line.size() <= width) return line;
  return absl::StrCat(line.substr(0, width - 3), "...");
}

// Where the job is at: its progress while it runs, why it waits while it cannot.
std::string ProgressColumn(const v1::Job& job) {
  if (!job.waiting().empty()) return absl::StrCat("waiting: ", job.waiting());
  // A finished job keeps its last report, which would read as unfinished.
  return job.state() == v1::RUNNING ? ProgressText(job.progress()) : "";
}

int ShowJob(const Connection& connection, const std::string& id) {
  absl::StatusOr<v1::Job> job = GetJob(connection, id);
  if (!job.ok()) return Fail(kCommand, job.status());
  absl::StatusOr<std::string> json = JobToJson(*job);
  if (!json.ok()) return Fail(kCommand, json.status());
  std::fputs(json->c_str(), stdout);
  return 0;
}

int ListJobs(const Connection& connection, v1::ListJobsRequest request, int limit) {
  std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(connection.channel());
  const int64_t now_ms = absl::ToUnixMillis(absl::Now());
  Table table({"ID", "KIND", "STATE", "ATTEMPT", "PROGRESS", "AGE", "ERROR"});
  int listed = 0;
  do {
    request.set_page_size(limit == 0 ? kMaxPageSize : std::min(limit - listed, kMaxPageSize));
    grpc::ClientContext context;
    connection.PrepareUnary(&context);
    v1::ListJobsResponse response;
    if (absl::Status s = connection.Check(stub->List(&context, request, &response)); !s.ok()) {
      return Fail(kCommand, s);
    }
    for (const v1::Job& job : response.jobs()) {
      table.AddRow({job.id(), job.kind(), StateName(job.state()),
                    absl::StrCat(job.attempt(), "/", job.max_attempts()), ProgressColumn(job),
                    AgeText(job.created_ms(), now_ms), Truncate(job.error(), kErrorWidth)});
      ++listed;
    }
    request.set_page_token(response.next_page_token());
  } while (!request.page_token().empty() && (limit == 0 || listed < limit));
  std::fputs(table.Render().c_str(), stdout);
  return 0;
}

}  // namespace

int RunJobsCommand(int argc, char** argv) {
  ConnectionFlags connection_flags;
  std::string state, kind, survey;
  int32_t limit = 50;
  FlagSet flags({.name = "scanforge jobs",
                 .summary = "lists jobs, newest first, or shows one job as JSON.",
                 .usage = "[--state=S,...] [--kind=KIND] [--survey=ID] [--limit=N] | JOB_ID",
                 .example = "scanforge jobs --state=QUEUED,RUNNING"});
  flags.Add("state", &state, "Only jobs in these states, comma-separated (e.g. QUEUED,RUNNING).");
  flags.Add("kind", &kind, "Only jobs of this kind.");
  flags.Add("survey", &survey, "Only jobs of this survey.");
  flags.Add("limit", &limit, "List at most this many jobs; 0: all.");
  AddConnectionFlags(flags, &connection_flags);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  const std::vector<std::string>& args = line.args();
  if (args.size() > 1) return UsageError(kCommand, "at most one job id");
  if (limit < 0) return UsageError(kCommand, "--limit: 0 or more");
  v1::ListJobsRequest request;
  absl::StatusOr<std::vector<v1::JobState>> states = ParseStates(state);
  if (!states.ok()) return UsageError(kCommand, states.status().message());
  for (v1::JobState state : *states) request.add_states(state);
  request.set_kind(kind);
  request.set_survey_id(survey);

  absl::StatusOr<Connection> connection = Connection::FromFlags(connection_flags);
  if (!connection.ok()) return Fail(kCommand, connection.status());
  if (args.size() == 1) return ShowJob(*connection, args[0]);
  return ListJobs(*connection, std::move(request), limit);
}

}  // namespace scanforge::cli
