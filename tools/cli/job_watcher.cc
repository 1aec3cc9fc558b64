#include "tools/cli/job_watcher.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/synchronization/mutex.h"
#include "common/cli/command_errors.h"
#include "common/cli/terminal.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "tools/cli/job_format.h"

namespace scanforge::cli {
namespace {

constexpr int kBarWidth = 24;

struct Tracked {
  std::string id;
  std::optional<v1::Job> job;  // as of the latest event
  absl::Status error;          // why the job could not be followed to its end
  bool done = false;
};

// The tracked jobs, shared by one stream thread per job and the thread that draws them.
class Board {
 public:
  explicit Board(const std::vector<std::string>& ids) {
    for (const std::string& id : ids) jobs_.emplace_back().id = id;
  }

  void Update(size_t i, const v1::Job& job) {
    absl::MutexLock lock(&mu_);
    jobs_[i].job = job;
    ++changes_;
  }
  void Finish(size_t i, absl::Status error) {
    absl::MutexLock lock(&mu_);
    jobs_[i].error = std::move(error);
    jobs_[i].done = true;
    ++changes_;
  }

  // Waits for a change since the last call and returns the jobs as they are then.
  std::vector<Tracked> NextChange() {
    absl::MutexLock lock(&mu_);
    auto changed = [this]() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) { return changes_ != seen_; };
    mu_.Await(absl::Condition(&changed));
    seen_ = changes_;
    return jobs_;
  }

 private:
  absl::Mutex mu_;
  std::vector<Tracked> jobs_ ABSL_GUARDED_BY(mu_);
  int64_t changes_ ABSL_GUARDED_BY(mu_) = 0;
  int64_t seen_ ABSL_GUARDED_BY(mu_) = -1;
};

// Streams the events of job `i` into the board until the job is final or the stream fails.
void Follow(const Connection& connection, Board& board, size_t i, const std::string& id) {
  std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(connection.channel());
  v1::WatchJobsRequest request;
  request.set_job_id(id);
  while (true) {
    grpc::ClientContext context;
    connection.PrepareStream(&context);
    std::unique_ptr<grpc::ClientReader<v1::JobEvent>> reader = stub->Watch(&context, request);
    v1::JobEvent event;
    bool finished = false;
    while (reader->Read(&event)) {
      board.Update(i, event.job());
      finished = IsFinal(event.job().state());
    }
    const absl::Status status = connection.Check(reader->Finish());
    // Fell too far behind and was dropped: a new watch starts from the current state.
    if (!finished && status.code() == absl::StatusCode::kResourceExhausted) continue;
    if (finished) {
      board.Finish(i, absl::OkStatus());
    } else if (status.ok()) {
      board.Finish(i, absl::UnavailableError(
                          "the watch ended before the job finished (is the gateway stopping?)"));
    } else {
      board.Finish(i, status);
    }
    return;
  }
}

std::string Line(const Tracked& tracked, size_t id_width) {
  std::string line = absl::StrFormat("%-*s  ", id_width, tracked.id);
  // The whole error goes to stderr at the end; the line only marks the job.
  if (!tracked.error.ok()) {
    return absl::StrCat(line, "cannot watch: ", absl::StatusCodeToString(tracked.error.code()));
  }
  if (!tracked.job.has_value()) return absl::StrCat(line, "...");
  const v1::Job& job = *tracked.job;
  absl::StrAppend(&line, job.kind(), "  ");
  if (IsFinal(job.state())) return absl::StrCat(line, OutcomeText(job));
  absl::StrAppend(&line, absl::StrFormat("%-7s", StateName(job.state())));
  if (job.state() == v1::RUNNING) {
    absl::StrAppend(&line, " ", ProgressBar(job.progress().fraction(), kBarWidth));
    if (!job.progress().stage().empty()) absl::StrAppend(&line, " ", ProgressText(job.progress()));
    if (!job.progress().message().empty()) absl::StrAppend(&line, ": ", job.progress().message());
  }
  if (job.attempt() > 1 || (job.state() == v1::QUEUED && job.attempt() > 0)) {
    absl::StrAppend(&line, " (attempt ", job.attempt(), " of ", job.max_attempts(), ")");
  }
  if (!job.waiting().empty()) absl::StrAppend(&line, "  waiting: ", job.waiting());
  return line;
}

}  // namespace

bool WatchUntilFinal(const Connection& connection, const std::vector<std::string>& job_ids,
                     absl::string_view command) {
  Board board(job_ids);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < job_ids.size(); ++i) {
    threads.emplace_back([&, i] { Follow(connection, board, i, job_ids[i]); });
  }
  size_t id_width = 0;
  for (const std::string& id : job_ids) id_width = std::max(id_width, id.size());

  // On a terminal every line is redrawn in place; elsewhere a line is printed when it changes,
  // so a log reads as a history.
  const bool tty = IsTty(stdout);
  std::vector<std::string> shown(job_ids.size());
  std::vector<Tracked> jobs;
  bool drawn = false;
  bool all_done = job_ids.empty();
  while (!all_done) {
    jobs = board.NextChange();
    all_done = true;
    if (tty && drawn) std::fputs(CursorUp(static_cast<int>(jobs.size())).c_str(), stdout);
    for (size_t i = 0; i < jobs.size(); ++i) {
      all_done = all_done && jobs[i].done;
      const bool started = jobs[i].job.has_value() || !jobs[i].error.ok();
      const std::string line = Line(jobs[i], id_width);
      if (tty) {
        std::printf("%s%s\n", kClearLine, line.c_str());
      } else if (started && line != shown[i]) {
        std::printf("%s\n", line.c_str());
      }
      shown[i] = line;
    }
    drawn = true;
    std::fflush(stdout);
  }
  for (std::thread& thread : threads) thread.join();

  bool all_succeeded = true;
  for (const Tracked& tracked : jobs) {
    if (!tracked.error.ok()) {
      // Name the job unless the gateway's message already does.
      const absl::string_view message = tracked.error.message();
      Fail(command, absl::StrContains(message, tracked.id)
                        ? tracked.error
                        : absl::Status(tracked.error.code(),
                                       absl::StrCat("job ", tracked.id, ": ", message)));
    }
    all_succeeded = all_succeeded && tracked.error.ok() && tracked.job.has_value() &&
                    tracked.job->state() == v1::SUCCEEDED;
  }
  return all_succeeded;
}

}  // namespace scanforge::cli
