// The job-queue benchmark: throughput of submit -> lease -> complete over gRPC, Watch latency of
// heartbeats, and the cost of a long history of finished jobs (tombstones) for leasing and for the
// restart recovery scan. Prints figures; asserts nothing about them. See bench/README.md.

#include <google/protobuf/struct.pb.h>
#include <grpcpp/client_context.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "absl/synchronization/notification.h"
#include "absl/time/time.h"
#include "common/jobs/service_registry.h"
#include "common/rpc/channel.h"
#include "common/rpc/status.h"
#include "common/store/blob_store.h"
#include "common/store/remote_store.h"
#include "common/store/rocks_database.h"
#include "common/util/clock.h"
#include "common/util/flags.h"
#include "gateway/gateway.h"
#include "gateway/job_queue.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "scanforge/v1/worker.grpc.pb.h"
#include "spdlog/sinks/basic_file_sink.h"
#include "spdlog/spdlog.h"
#include "worker/grpc_job_broker.h"
#include "worker/worker.h"

ABSL_FLAG(int32_t, jobs, 20000, "Jobs per throughput phase (WAL, fsync off).");
ABSL_FLAG(int32_t, workers, 4, "Worker objects, each with its own channel, concurrency 1.");
ABSL_FLAG(int32_t, submitters, 2, "Threads calling JobService.Submit.");
ABSL_FLAG(std::string, bench_dir, "",
          "Where the benchmark databases go, one subdirectory per run (replaced if present, left "
          "afterwards). Empty: a fresh temporary directory, removed afterwards.");
ABSL_FLAG(bool, with_fsync, false,
          "Also run the throughput benchmark with the WAL fsynced on every write.");
ABSL_FLAG(int32_t, sync_jobs, 2000,
          "Jobs per throughput phase of the --with_fsync run (each write waits for an fsync).");
ABSL_FLAG(int32_t, heartbeats, 200, "Heartbeats of the Watch latency benchmark.");
ABSL_FLAG(int32_t, heartbeat_gap_ms, 5, "Pause between two heartbeats of the latency benchmark.");
ABSL_FLAG(int32_t, history, 100000, "Finished jobs of the history benchmark.");
ABSL_FLAG(int32_t, cycles, 1000, "Measured submit+lease+complete cycles of the history benchmark.");
ABSL_FLAG(std::string, scenarios, "throughput,latency,history",
          "Comma-separated benchmarks to run: throughput, latency, history.");
ABSL_FLAG(std::string, log_file, "",
          "Write the gateway's and workers' info logs (several lines per job) to this file. Empty: "
          "log warnings only, to stderr.");

namespace scanforge {
namespace {

using SteadyClock = std::chrono::steady_clock;
using TimePoint = SteadyClock::time_point;

constexpr char kNoopKind[] = "bench.noop";
constexpr char kLatencyKind[] = "bench.latency";
constexpr char kOperatorToken[] = "bench-operator-token-0123456789";
constexpr char kWorkerToken[] = "bench-worker-token-0123456789ab";
constexpr char kViewerToken[] = "bench-viewer-token-0123456789ab";
constexpr auto kCallTimeout = std::chrono::seconds(30);

double Seconds(TimePoint begin, TimePoint end) {
  return std::chrono::duration<double>(end - begin).count();
}
double Millis(TimePoint begin, TimePoint end) {
  return std::chrono::duration<double, std::milli>(end - begin).count();
}
double Micros(TimePoint begin, TimePoint end) {
  return std::chrono::duration<double, std::micro>(end - begin).count();
}

// CPU seconds used by the whole process (every thread: client, gateway and workers alike).
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

// CPU seconds used by every process on the machine, and stolen by the hypervisor, from
// /proc/stat; zeros where it cannot be read.
struct MachineCpu {
  double busy = 0;
  double steal = 0;
  int64_t clones = 0;  // processes and threads created since boot
};

MachineCpu ReadMachineCpu() {
  MachineCpu cpu;
  std::ifstream in("/proc/stat");
  std::string name;
  double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
  if (!(in >> name >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal) ||
      name != "cpu") {
    return cpu;
  }
  const double hz = static_cast<double>(sysconf(_SC_CLK_TCK));
  cpu.busy = (user + nice + system + irq + softirq) / hz;
  cpu.steal = steal / hz;
  std::string line;
  while (std::getline(in, line)) {
    absl::string_view rest = line;
    if (absl::ConsumePrefix(&rest, "processes ")) {
      if (!absl::SimpleAtoi(rest, &cpu.clones)) cpu.clones = 0;
      break;
    }
  }
  return cpu;
}

// Wall time and CPU time of a stretch of the benchmark.
class Stopwatch {
 public:
  Stopwatch() : wall_(SteadyClock::now()), cpu_(ProcessCpuSeconds()), machine_(ReadMachineCpu()) {}
  TimePoint start() const { return wall_; }
  double CpuSeconds() const { return ProcessCpuSeconds() - cpu_; }
  // Threads (and processes, machine-wide) created since the start.
  int64_t Clones() const { return ReadMachineCpu().clones - machine_.clones; }
  // Cores this process kept busy on average between the start and `end`, and those that other
  // processes used (a benchmark on a shared machine is only as good as this figure is small).
  std::string CpuNote(TimePoint end) const {
    const double secs = std::max(Seconds(wall_, end), 1e-9);
    const double ours = ProcessCpuSeconds() - cpu_;
    const MachineCpu machine = ReadMachineCpu();
    const double others = std::max(0.0, machine.busy - machine_.busy - ours);
    return absl::StrFormat("this process %.2f cores, other processes %.2f, steal %.2f", ours / secs,
                           others / secs, (machine.steal - machine_.steal) / secs);
  }

 private:
  TimePoint wall_;
  double cpu_;
  MachineCpu machine_;
};

struct Percentiles {
  double mean = 0, p50 = 0, p90 = 0, p99 = 0, max = 0;
};

Percentiles Summarize(std::vector<double> values) {
  Percentiles p;
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  auto rank = [&values](double q) {
    size_t i = static_cast<size_t>(q * static_cast<double>(values.size()) + 0.999999);
    return values[std::clamp<size_t>(i, 1, values.size()) - 1];
  };
  double sum = 0;
  for (double v : values) sum += v;
  p.mean = sum / static_cast<double>(values.size());
  p.p50 = rank(0.50);
  p.p90 = rank(0.90);
  p.p99 = rank(0.99);
  p.max = values.back();
  return p;
}

std::string Format(const Percentiles& p, absl::string_view unit) {
  return absl::StrFormat("mean %.3f, p50 %.3f, p90 %.3f, p99 %.3f, max %.3f %s", p.mean, p.p50,
                         p.p90, p.p99, p.max, unit);
}

void Print(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

uint64_t DirectoryBytes(const std::string& path) {
  uint64_t total = 0;
  std::error_code error;
  for (auto it = std::filesystem::recursive_directory_iterator(path, error);
       !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
    if (it->is_regular_file(error)) total += it->file_size(error);
  }
  return total;
}

// A fresh, empty directory `name` under the benchmark's data directory.
absl::StatusOr<std::string> FreshDir(const std::string& root, absl::string_view name) {
  const std::string path = absl::StrCat(root, "/", name);
  std::error_code error;
  std::filesystem::remove_all(path, error);
  std::filesystem::create_directories(path, error);
  if (error)
    return absl::InternalError(absl::StrCat("cannot create ", path, ": ", error.message()));
  return path;
}

absl::StatusOr<std::string> WriteTokensFile(const std::string& dir) {
  const std::string path = dir + "/tokens";
  std::ofstream out(path);
  out << "# scanforge benchmark tokens\n"
      << "operator " << kOperatorToken << "\n"
      << "worker " << kWorkerToken << "\n"
      << "viewer " << kViewerToken << "\n";
  out.close();
  if (!out) return absl::InternalError(absl::StrCat("cannot write ", path));
  return path;
}

absl::StatusOr<GatewayChannel> Connect(int port, absl::string_view token) {
  ChannelOptions options;
  options.target = absl::StrCat("127.0.0.1:", port);
  options.token = std::string(token);
  return GatewayChannel::Open(options);
}

void SetDeadline(grpc::ClientContext* context) {
  context->set_deadline(std::chrono::system_clock::now() + kCallTimeout);
}

// Counts the events of one JobService.Watch stream of every job by (survey, state), remembering
// when the last of each arrived.
class EventCounter {
 public:
  explicit EventCounter(const GatewayChannel& channel) : channel_(channel) {}
  ~EventCounter() { Stop(); }

  void Start() {
    stub_ = v1::JobService::NewStub(channel_.channel());
    channel_.Prepare(&context_);
    reader_ = stub_->Watch(&context_, v1::WatchJobsRequest());
    thread_ = std::thread([this] { Read(); });
  }

  void Stop() {
    if (!thread_.joinable()) return;
    context_.TryCancel();
    thread_.join();
  }

  // Waits until `count` jobs of `survey` were seen in `state`; returns when the last one arrived.
  absl::StatusOr<TimePoint> WaitFor(const std::string& survey, v1::JobState state, int64_t count,
                                    absl::Duration timeout) {
    const std::string key = Key(survey, state);
    absl::MutexLock lock(&mu_);
    auto reached = [&]() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) {
      return counts_[key] >= count || ended_;
    };
    if (!mu_.AwaitWithTimeout(absl::Condition(&reached), timeout)) {
      return absl::DeadlineExceededError(
          absl::StrCat("saw ", counts_[key], " of ", count, " ", v1::JobState_Name(state),
                       " events of ", survey, " in ", absl::FormatDuration(timeout)));
    }
    if (counts_[key] < count) {
      return absl::AbortedError(absl::StrCat("the watch ended: ", status_.ToString()));
    }
    return last_[key];
  }

  int64_t Count(const std::string& survey, v1::JobState state) {
    absl::MutexLock lock(&mu_);
    return counts_[Key(survey, state)];
  }

 private:
  static std::string Key(absl::string_view survey, v1::JobState state) {
    return absl::StrCat(survey, "/", static_cast<int>(state));
  }

  void Read() {
    v1::JobEvent event;
    while (reader_->Read(&event)) {
      const TimePoint now = SteadyClock::now();
      const std::string key = Key(event.job().survey_id(), event.job().state());
      absl::MutexLock lock(&mu_);
      ++counts_[key];
      last_[key] = now;
    }
    grpc::Status status = reader_->Finish();
    absl::MutexLock lock(&mu_);
    ended_ = true;
    status_ = FromGrpcStatus(status);
  }

  GatewayChannel channel_;
  std::unique_ptr<v1::JobService::Stub> stub_;
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReader<v1::JobEvent>> reader_;
  std::thread thread_;
  absl::Mutex mu_;
  absl::flat_hash_map<std::string, int64_t> counts_ ABSL_GUARDED_BY(mu_);
  absl::flat_hash_map<std::string, TimePoint> last_ ABSL_GUARDED_BY(mu_);
  bool ended_ ABSL_GUARDED_BY(mu_) = false;
  absl::Status status_ ABSL_GUARDED_BY(mu_);
};

absl::StatusOr<v1::Job> SubmitOne(v1::JobService::Stub* stub, const GatewayChannel& channel,
                                  absl::string_view kind, absl::string_view survey) {
  grpc::ClientContext context;
  channel.Prepare(&context);
  SetDeadline(&context);
  v1::SubmitJobRequest request;
  request.set_kind(std::string(kind));
  request.set_queue_unserved(true);  // workers may not have announced their kinds yet
  request.set_survey_id(std::string(survey));
  v1::SubmitJobResponse response;
  absl::Status status = FromGrpcStatus(stub->Submit(&context, request, &response));
  if (!status.ok()) return status;
  return response.job();
}

// Submits `jobs` jobs of `kind` and `survey` from `threads` threads at once, each with its own
// stub on the shared operator channel. Returns when the last submission was answered.
absl::StatusOr<TimePoint> SubmitAll(const GatewayChannel& channel, int jobs, int threads,
                                    absl::string_view kind, absl::string_view survey) {
  std::vector<std::thread> pool;
  absl::Mutex mu;
  absl::Status first_error;
  for (int t = 0; t < threads; ++t) {
    const int share = jobs / threads + (t < jobs % threads ? 1 : 0);
    pool.emplace_back([&, share] {
      std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(channel.channel());
      for (int i = 0; i < share; ++i) {
        absl::StatusOr<v1::Job> job = SubmitOne(stub.get(), channel, kind, survey);
        if (!job.ok()) {
          absl::MutexLock lock(&mu);
          if (first_error.ok()) first_error = job.status();
          return;
        }
      }
    });
  }
  for (std::thread& thread : pool) thread.join();
  if (!first_error.ok()) return first_error;
  return SteadyClock::now();
}

// Keeps `threads` threads submitting jobs of `kind` until stopped: the background load of the
// loaded latency measurement.
class BackgroundLoad {
 public:
  BackgroundLoad(const GatewayChannel& channel, int threads, absl::string_view kind) {
    for (int t = 0; t < threads; ++t) {
      threads_.emplace_back([this, &channel, kind = std::string(kind)] {
        std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(channel.channel());
        while (!stop_.HasBeenNotified()) {
          if (SubmitOne(stub.get(), channel, kind, "bench-load").ok()) submitted_.fetch_add(1);
        }
      });
    }
  }
  ~BackgroundLoad() { Stop(); }
  int64_t Stop() {
    if (!stop_.HasBeenNotified()) stop_.Notify();
    for (std::thread& thread : threads_) {
      if (thread.joinable()) thread.join();
    }
    return submitted_.load();
  }

 private:
  absl::Notification stop_;
  std::atomic<int64_t> submitted_{0};
  std::vector<std::thread> threads_;
};

// An in-process gateway on a loopback port with auth on.
absl::StatusOr<std::unique_ptr<Gateway>> StartGateway(const std::string& dir, bool sync_writes) {
  absl::StatusOr<std::string> tokens = WriteTokensFile(dir);
  if (!tokens.ok()) return tokens.status();
  GatewayOptions options;
  options.listen = "127.0.0.1:0";
  options.data_dir = dir + "/data";
  options.tokens_file = *tokens;
  options.database.sync_writes = sync_writes;
  return Gateway::Start(options);
}

// One service whose one kind does nothing: the bench measures the queue, not a job.
absl::StatusOr<ServiceRegistry> NoopRegistry() {
  return ServiceRegistry::Create(
      {{.name = "bench",
        .summary = "no-op jobs",
        .kinds = {{.kind = kNoopKind,
                   .params = google::protobuf::Struct::descriptor(),
                   .run = [](JobContext&) { return absl::OkStatus(); }}}}});
}

// Workers as a separate worker process would run them: each with its own channel (worker token),
// GrpcJobBroker and RemoteStore.
class WorkerPool {
 public:
  WorkerPool(int port, int count, const ServiceRegistry* registry) {
    for (int i = 0; i < count; ++i) {
      absl::StatusOr<GatewayChannel> channel = Connect(port, kWorkerToken);
      if (!channel.ok()) {
        status_ = channel.status();
        return;
      }
      brokers_.push_back(std::make_unique<GrpcJobBroker>(*channel));
      stores_.push_back(std::make_unique<RemoteStore>(*channel));
      WorkerOptions options;
      options.worker_id = absl::StrCat("bench-worker-", i);
      options.kinds = {kNoopKind};
      options.concurrency = 1;
      options.lease_wait = absl::Seconds(1);
      options.heartbeat_interval = absl::Seconds(1);
      workers_.push_back(std::make_unique<Worker>(std::move(options), registry,
                                                  brokers_.back().get(), stores_.back().get()));
    }
  }
  ~WorkerPool() { Stop(); }

  const absl::Status& status() const { return status_; }
  int64_t finished() const {
    int64_t total = 0;
    for (const auto& worker : workers_) total += worker->jobs_finished();
    return total;
  }
  void Start() {
    for (auto& worker : workers_) worker->Start();
  }
  // Stops every worker at once; each returns within its long poll.
  void Stop() {
    std::vector<std::thread> stoppers;
    for (auto& worker : workers_) {
      stoppers.emplace_back([w = worker.get()] { w->Stop(absl::Seconds(5)); });
    }
    for (std::thread& thread : stoppers) thread.join();
  }

 private:
  absl::Status status_;
  std::vector<std::unique_ptr<GrpcJobBroker>> brokers_;
  std::vector<std::unique_ptr<RemoteStore>> stores_;
  std::vector<std::unique_ptr<Worker>> workers_;
};

struct Config {
  std::string root;
  int jobs = 0;
  int workers = 0;
  int submitters = 0;
  int heartbeats = 0;
  int heartbeat_gap_ms = 0;
  int history = 0;
  int cycles = 0;
};

absl::Duration TimeoutFor(int jobs) { return absl::Seconds(120) + absl::Milliseconds(50) * jobs; }

// Subscribes a Watch of every job and waits until it provably sees events: a warm-up job is
// submitted (and cancelled) until its QUEUED event arrives.
absl::Status AwaitWatchLive(EventCounter& counter, v1::JobService::Stub* stub,
                            const GatewayChannel& channel) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    // No worker hosts this kind, so the job stays queued until cancelled.
    absl::StatusOr<v1::Job> job = SubmitOne(stub, channel, kLatencyKind, "bench-warmup");
    if (!job.ok()) return job.status();
    absl::StatusOr<TimePoint> seen =
        counter.WaitFor("bench-warmup", v1::QUEUED, 1, absl::Milliseconds(500));
    grpc::ClientContext context;
    channel.Prepare(&context);
    SetDeadline(&context);
    v1::CancelJobRequest cancel;
    cancel.set_id(job->id());
    v1::Job cancelled;
    if (absl::Status s = FromGrpcStatus(stub->Cancel(&context, cancel, &cancelled)); !s.ok()) {
      return s;
    }
    if (seen.ok()) return absl::OkStatus();
  }
  return absl::DeadlineExceededError("the Watch stream never delivered an event");
}

// Scenario a: throughput over gRPC with auth on, in three phases on one gateway.
absl::Status RunThroughput(const Config& config, bool sync_writes, int jobs) {
  const std::string label = sync_writes ? "throughput, WAL fsync on" : "throughput, WAL";
  absl::StatusOr<std::string> dir =
      FreshDir(config.root, sync_writes ? "throughput-sync" : "throughput");
  if (!dir.ok()) return dir.status();
  absl::StatusOr<std::unique_ptr<Gateway>> gateway = StartGateway(*dir, sync_writes);
  if (!gateway.ok()) return gateway.status();
  const int port = (*gateway)->port();

  absl::StatusOr<GatewayChannel> operator_channel = Connect(port, kOperatorToken);
  if (!operator_channel.ok()) return operator_channel.status();
  absl::StatusOr<GatewayChannel> viewer_channel = Connect(port, kViewerToken);
  if (!viewer_channel.ok()) return viewer_channel.status();
  std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(operator_channel->channel());

  EventCounter counter(*viewer_channel);
  counter.Start();
  if (absl::Status s = AwaitWatchLive(counter, stub.get(), *operator_channel); !s.ok()) return s;

  absl::StatusOr<ServiceRegistry> registry = NoopRegistry();
  if (!registry.ok()) return registry.status();
  WorkerPool workers(port, config.workers, &*registry);
  if (!workers.status().ok()) return workers.status();

  Print(
      absl::StrFormat("[%s] %d jobs per phase, %d submitter thread(s), %d worker(s) x "
                      "concurrency 1, auth on, loopback",
                      label, jobs, config.submitters, config.workers));

  // Phase 1: submissions alone, no worker running.
  {
    Stopwatch span;
    absl::StatusOr<TimePoint> done =
        SubmitAll(*operator_channel, jobs, config.submitters, kNoopKind, "bench-backlog");
    if (!done.ok()) return done.status();
    const std::string cpu = span.CpuNote(*done);
    const double cpu_per_job = span.CpuSeconds() * 1e6 / jobs;
    const double clones = static_cast<double>(span.Clones()) / jobs;
    absl::StatusOr<TimePoint> watched =
        counter.WaitFor("bench-backlog", v1::QUEUED, jobs, TimeoutFor(jobs));
    if (!watched.ok()) return watched.status();
    const double secs = Seconds(span.start(), *done);
    Print(absl::StrFormat(
        "[%s] submit only (no workers):          %6d jobs in %7.3f s = %7.0f jobs/s  "
        "(%.0f us per Submit call, %.0f us CPU/job, %.1f threads created/job; the last QUEUED "
        "event reached the Watch %+.1f ms from the last reply; %s)",
        label, jobs, secs, jobs / secs, secs * 1e6 * config.submitters / jobs, cpu_per_job, clones,
        Millis(*done, *watched), cpu));
  }

  // Phase 2: the workers drain that backlog: lease -> complete only.
  {
    Stopwatch span;
    workers.Start();
    absl::StatusOr<TimePoint> done =
        counter.WaitFor("bench-backlog", v1::SUCCEEDED, jobs, TimeoutFor(jobs));
    if (!done.ok()) return done.status();
    const double secs = Seconds(span.start(), *done);
    Print(absl::StrFormat(
        "[%s] drain backlog (lease -> complete): %6d jobs in %7.3f s = %7.0f jobs/s  "
        "(%.0f us CPU/job, %.1f threads created/job; %s)",
        label, jobs, secs, jobs / secs, span.CpuSeconds() * 1e6 / jobs,
        static_cast<double>(span.Clones()) / jobs, span.CpuNote(*done)));
  }

  // Phase 3: end to end, submitters and workers at once; from the first submission until the
  // Watch has seen the last job SUCCEEDED.
  {
    Stopwatch span;
    absl::StatusOr<TimePoint> submitted =
        SubmitAll(*operator_channel, jobs, config.submitters, kNoopKind, "bench-e2e");
    if (!submitted.ok()) return submitted.status();
    absl::StatusOr<TimePoint> done =
        counter.WaitFor("bench-e2e", v1::SUCCEEDED, jobs, TimeoutFor(jobs));
    if (!done.ok()) return done.status();
    const double secs = Seconds(span.start(), *done);
    const double submit_secs = Seconds(span.start(), *submitted);
    Print(absl::StrFormat(
        "[%s] end to end submit->lease->complete: %6d jobs in %7.3f s = %7.0f jobs/s  "
        "(the submissions took %.3f s = %.0f jobs/s; %.0f us CPU/job, %.1f threads created/job; "
        "%s)",
        label, jobs, secs, jobs / secs, submit_secs, jobs / submit_secs,
        span.CpuSeconds() * 1e6 / jobs, static_cast<double>(span.Clones()) / jobs,
        span.CpuNote(*done)));
  }

  // Phase 4: the same without the Watch stream: what three events per job cost a gateway whose
  // every job is watched. The end is found by polling the queue in process.
  counter.Stop();
  absl::SleepFor(absl::Milliseconds(500));  // the gateway notices the cancelled Watch
  {
    JobQueue* queue = (*gateway)->queue();
    Stopwatch span;
    absl::StatusOr<TimePoint> submitted =
        SubmitAll(*operator_channel, jobs, config.submitters, kNoopKind, "bench-e2e-nowatch");
    if (!submitted.ok()) return submitted.status();
    const absl::Time give_up = absl::Now() + TimeoutFor(jobs);
    while (queue->active_jobs() > 0 && absl::Now() < give_up) {
      absl::SleepFor(absl::Milliseconds(1));
    }
    const TimePoint done = SteadyClock::now();
    if (queue->active_jobs() > 0) return absl::DeadlineExceededError("jobs left unfinished");
    const double secs = Seconds(span.start(), done);
    const double submit_secs = Seconds(span.start(), *submitted);
    Print(absl::StrFormat(
        "[%s] same, no Watch stream open:         %6d jobs in %7.3f s = %7.0f jobs/s  "
        "(the submissions took %.3f s = %.0f jobs/s; %.0f us CPU/job, %.1f threads created/job; "
        "%s)",
        label, jobs, secs, jobs / secs, submit_secs, jobs / submit_secs,
        span.CpuSeconds() * 1e6 / jobs, static_cast<double>(span.Clones()) / jobs,
        span.CpuNote(done)));
  }
  const int64_t failed =
      counter.Count("bench-backlog", v1::FAILED) + counter.Count("bench-e2e", v1::FAILED);
  if (failed > 0) Print(absl::StrFormat("[%s] WARNING: %d job(s) FAILED", label, failed));

  workers.Stop();
  counter.Stop();
  (*gateway)->Shutdown();
  return absl::OkStatus();
}

// One worker-like client holding a lease and heartbeating, and a Watch of that job.
absl::StatusOr<Percentiles> MeasureWatchLatency(int port, const Config& config,
                                                Percentiles* rpc_latency) {
  absl::StatusOr<GatewayChannel> operator_channel = Connect(port, kOperatorToken);
  if (!operator_channel.ok()) return operator_channel.status();
  absl::StatusOr<GatewayChannel> worker_channel = Connect(port, kWorkerToken);
  if (!worker_channel.ok()) return worker_channel.status();
  absl::StatusOr<GatewayChannel> viewer_channel = Connect(port, kViewerToken);
  if (!viewer_channel.ok()) return viewer_channel.status();
  std::unique_ptr<v1::JobService::Stub> jobs = v1::JobService::NewStub(operator_channel->channel());
  std::unique_ptr<v1::JobService::Stub> watcher =
      v1::JobService::NewStub(viewer_channel->channel());
  std::unique_ptr<v1::WorkerService::Stub> worker =
      v1::WorkerService::NewStub(worker_channel->channel());

  absl::StatusOr<v1::Job> job =
      SubmitOne(jobs.get(), *operator_channel, kLatencyKind, "bench-latency");
  if (!job.ok()) return job.status();

  // The reader notes when each heartbeat's event ("hb <i>") arrives.
  const int n = config.heartbeats;
  absl::Mutex mu;
  std::vector<std::optional<TimePoint>> received(n);
  bool first_event = false;
  grpc::ClientContext watch_context;
  viewer_channel->Prepare(&watch_context);
  v1::WatchJobsRequest watch_request;
  watch_request.set_job_id(job->id());
  std::unique_ptr<grpc::ClientReader<v1::JobEvent>> reader =
      watcher->Watch(&watch_context, watch_request);
  std::thread reader_thread([&] {
    v1::JobEvent event;
    while (reader->Read(&event)) {
      const TimePoint now = SteadyClock::now();
      absl::MutexLock lock(&mu);
      first_event = true;
      absl::string_view message = event.job().progress().message();
      int index = -1;
      if (absl::ConsumePrefix(&message, "hb ") && absl::SimpleAtoi(message, &index) && index >= 0 &&
          index < n && !received[index].has_value()) {
        received[index] = now;
      }
    }
    reader->Finish().ok();
  });
  auto finish_reader = [&] {
    watch_context.TryCancel();
    reader_thread.join();
  };

  // The first event of a watch of one job is its state: from then on the watch is subscribed.
  bool subscribed = false;
  {
    absl::MutexLock lock(&mu);
    subscribed = mu.AwaitWithTimeout(absl::Condition(&first_event), absl::Seconds(10));
  }
  if (!subscribed) {
    finish_reader();
    return absl::DeadlineExceededError("no first event on the Watch");
  }

  v1::LeaseResponse lease;
  {
    grpc::ClientContext context;
    worker_channel->Prepare(&context);
    SetDeadline(&context);
    v1::LeaseRequest request;
    request.set_worker_id("bench-latency-worker");
    request.add_kinds(kLatencyKind);
    request.set_wait_ms(10'000);
    absl::Status s = FromGrpcStatus(worker->Lease(&context, request, &lease));
    if (!s.ok() || !lease.granted() || lease.job().id() != job->id()) {
      finish_reader();
      return s.ok() ? absl::InternalError("the latency job was not leased") : s;
    }
  }

  std::vector<double> latencies;
  std::vector<double> rpcs;
  for (int i = 0; i < n; ++i) {
    v1::HeartbeatRequest request;
    request.set_job_id(job->id());
    request.set_lease_epoch(lease.job().lease_epoch());
    request.mutable_progress()->set_stage("bench");
    request.mutable_progress()->set_fraction(static_cast<double>(i + 1) / n);
    request.mutable_progress()->set_message(absl::StrCat("hb ", i));
    grpc::ClientContext context;
    worker_channel->Prepare(&context);
    SetDeadline(&context);
    v1::HeartbeatResponse response;
    const TimePoint sent = SteadyClock::now();
    absl::Status s = FromGrpcStatus(worker->Heartbeat(&context, request, &response));
    const TimePoint answered = SteadyClock::now();
    if (!s.ok() || response.lease_lost() || response.cancelled()) {
      finish_reader();
      return s.ok() ? absl::InternalError("the latency job's lease was lost") : s;
    }
    bool arrived = false;
    {
      absl::MutexLock lock(&mu);
      auto seen = [&received, i]() { return received[i].has_value(); };
      arrived = mu.AwaitWithTimeout(absl::Condition(&seen), absl::Seconds(10));
      if (arrived) latencies.push_back(Millis(sent, *received[i]));
    }
    if (!arrived) {
      finish_reader();
      return absl::DeadlineExceededError(absl::StrCat("heartbeat ", i, " never reached the Watch"));
    }
    rpcs.push_back(Millis(sent, answered));
    absl::SleepFor(absl::Milliseconds(config.heartbeat_gap_ms));
  }

  {
    grpc::ClientContext context;
    worker_channel->Prepare(&context);
    SetDeadline(&context);
    v1::CompleteRequest request;
    request.set_job_id(job->id());
    request.set_lease_epoch(lease.job().lease_epoch());
    v1::CompleteResponse response;
    worker->Complete(&context, request, &response).ok();
  }
  finish_reader();
  *rpc_latency = Summarize(rpcs);
  return Summarize(latencies);
}

// Scenario b: heartbeat -> Watch event latency, on an idle gateway and under a submit -> lease ->
// complete load.
absl::Status RunLatency(const Config& config) {
  absl::StatusOr<std::string> dir = FreshDir(config.root, "latency");
  if (!dir.ok()) return dir.status();
  absl::StatusOr<std::unique_ptr<Gateway>> gateway = StartGateway(*dir, /*sync_writes=*/false);
  if (!gateway.ok()) return gateway.status();
  const int port = (*gateway)->port();

  Percentiles rpc;
  Stopwatch idle_span;
  absl::StatusOr<Percentiles> idle = MeasureWatchLatency(port, config, &rpc);
  if (!idle.ok()) return idle.status();
  const std::string idle_cpu = idle_span.CpuNote(SteadyClock::now());
  Print(absl::StrFormat("[watch latency, idle]   heartbeat -> Watch event over %d heartbeats: %s",
                        config.heartbeats, Format(*idle, "ms")));
  Print(absl::StrFormat("[watch latency, idle]   (the Heartbeat RPC itself:                  %s)",
                        Format(rpc, "ms")));
  Print(absl::StrFormat("[watch latency, idle]   (%s)", idle_cpu));

  absl::StatusOr<ServiceRegistry> registry = NoopRegistry();
  if (!registry.ok()) return registry.status();
  WorkerPool workers(port, config.workers, &*registry);
  if (!workers.status().ok()) return workers.status();
  absl::StatusOr<GatewayChannel> operator_channel = Connect(port, kOperatorToken);
  if (!operator_channel.ok()) return operator_channel.status();
  workers.Start();
  const int64_t finished_before = workers.finished();
  Stopwatch span;
  BackgroundLoad load(*operator_channel, config.submitters, kNoopKind);
  absl::SleepFor(absl::Milliseconds(500));  // let the load settle
  absl::StatusOr<Percentiles> loaded = MeasureWatchLatency(port, config, &rpc);
  const int64_t submitted = load.Stop();
  const TimePoint end = SteadyClock::now();
  if (!loaded.ok()) return loaded.status();
  Print(absl::StrFormat("[watch latency, loaded] heartbeat -> Watch event over %d heartbeats: %s",
                        config.heartbeats, Format(*loaded, "ms")));
  Print(absl::StrFormat("[watch latency, loaded] (the Heartbeat RPC itself:                  %s)",
                        Format(rpc, "ms")));
  const int64_t finished = workers.finished() - finished_before;
  Print(absl::StrFormat(
      "[watch latency, loaded] (load: %d submitter(s) + %d workers: %.0f jobs/s submitted, %.0f "
      "jobs/s completed; %s)",
      config.submitters, config.workers, submitted / Seconds(span.start(), end),
      finished / Seconds(span.start(), end), span.CpuNote(end)));
  workers.Stop();
  (*gateway)->Shutdown();
  return absl::OkStatus();
}

// A RocksDatabase + JobQueue opened directly, without gRPC.
struct DirectQueue {
  std::unique_ptr<RocksDatabase> database;
  std::unique_ptr<BlobStore> blobs;
  std::unique_ptr<JobQueue> queue;

  // The queue first: it refers to the database.
  void Close() {
    queue.reset();
    blobs.reset();
    database.reset();
  }
};

struct OpenTimes {
  double database_ms = 0;  // RocksDatabase::Open: includes the WAL replay
  double queue_ms = 0;     // JobQueue::Open: compaction of `queue` and the recovery scan
};

absl::StatusOr<DirectQueue> OpenDirect(const std::string& path, OpenTimes* times) {
  DirectQueue direct;
  const TimePoint t0 = SteadyClock::now();
  absl::StatusOr<std::unique_ptr<RocksDatabase>> database =
      RocksDatabase::Open(path, RocksDatabaseOptions());
  if (!database.ok()) return database.status();
  direct.database = *std::move(database);
  const TimePoint t1 = SteadyClock::now();
  direct.blobs = std::make_unique<BlobStore>(direct.database.get(), Clock::Real());
  absl::StatusOr<std::unique_ptr<JobQueue>> queue =
      JobQueue::Open(direct.database.get(), direct.blobs.get(), JobQueueOptions(), Clock::Real());
  if (!queue.ok()) return queue.status();
  direct.queue = *std::move(queue);
  const TimePoint t2 = SteadyClock::now();
  if (times != nullptr) {
    times->database_ms = Millis(t0, t1);
    times->queue_ms = Millis(t1, t2);
  }
  return direct;
}

struct CycleTimes {
  std::vector<double> submit_us, lease_us, complete_us, cycle_us;
};

// Submit, lease and complete one job; appends each step's time to `times` when given.
absl::Status Cycle(JobQueue* queue, CycleTimes* times) {
  static const std::vector<std::string> kKinds = {kNoopKind};
  v1::SubmitJobRequest submit;
  submit.set_kind(kNoopKind);
  submit.set_queue_unserved(true);
  const TimePoint t0 = SteadyClock::now();
  absl::StatusOr<v1::SubmitJobResponse> submitted = queue->Submit(submit);
  if (!submitted.ok()) return submitted.status();
  const TimePoint t1 = SteadyClock::now();
  absl::StatusOr<std::optional<v1::Job>> leased =
      queue->Lease("bench-history", kKinds, absl::ZeroDuration());
  if (!leased.ok()) return leased.status();
  if (!leased->has_value() || (*leased)->id() != submitted->job().id()) {
    return absl::InternalError("the fresh job was not leased");
  }
  const TimePoint t2 = SteadyClock::now();
  v1::CompleteRequest complete;
  complete.set_job_id((*leased)->id());
  complete.set_lease_epoch((*leased)->lease_epoch());
  if (absl::Status s = queue->Complete(complete); !s.ok()) return s;
  const TimePoint t3 = SteadyClock::now();
  if (times != nullptr) {
    times->submit_us.push_back(Micros(t0, t1));
    times->lease_us.push_back(Micros(t1, t2));
    times->complete_us.push_back(Micros(t2, t3));
    times->cycle_us.push_back(Micros(t0, t3));
  }
  return absl::OkStatus();
}

absl::StatusOr<CycleTimes> MeasureCycles(JobQueue* queue, int cycles) {
  CycleTimes times;
  for (int i = 0; i < cycles; ++i) {
    if (absl::Status s = Cycle(queue, &times); !s.ok()) return s;
  }
  return times;
}

void PrintCycles(absl::string_view label, const CycleTimes& times) {
  const Percentiles lease = Summarize(times.lease_us);
  const Percentiles cycle = Summarize(times.cycle_us);
  Print(absl::StrFormat(
      "[history] %-30s lease %.1f us mean (p99 %.1f); submit %.1f, complete %.1f us mean; whole "
      "cycle %.1f us mean (p99 %.1f) over %d cycles",
      label, lease.mean, lease.p99, Summarize(times.submit_us).mean,
      Summarize(times.complete_us).mean, cycle.mean, cycle.p99,
      static_cast<int>(times.cycle_us.size())));
}

void PrintOpen(absl::string_view label, const OpenTimes& times) {
  Print(absl::StrFormat(
      "[history] %-30s reopen %8.1f ms = RocksDatabase::Open %8.1f ms + JobQueue::Open %8.1f ms",
      label, times.database_ms + times.queue_ms, times.database_ms, times.queue_ms));
}

// Entries and deletions (tombstones) in the SST files of the `queue` column family.
std::string QueueTableStats(RocksDatabase* database) {
  std::string props;
  if (!database->db()->GetProperty(database->handle(Column::kQueue),
                                   "rocksdb.aggregated-table-properties", &props)) {
    return "no table properties";
  }
  auto field = [&props](absl::string_view name) -> std::string {
    const std::string key = absl::StrCat(name, "=");
    const size_t at = props.find(key);
    if (at == std::string::npos) return "?";
    const size_t begin = at + key.size();
    return props.substr(begin, props.find(';', begin) - begin);
  };
  return absl::StrCat(field("# entries"), " entries of which ", field("# deletions"), " deletions");
}

// The restart with unfinished jobs, and with their tombstones in SST files: `history` jobs are
// submitted as a backlog (the restart must load them all), then drained, so that the queue's
// puts and SingleDeletes lie in different files and the compaction at open has to meet them.
absl::Status RunBacklog(const Config& config) {
  if (config.history == 0) return absl::OkStatus();
  absl::StatusOr<std::string> dir = FreshDir(config.root, "history-backlog");
  if (!dir.ok()) return dir.status();
  const std::string path = *dir + "/db";
  {
    absl::StatusOr<DirectQueue> direct = OpenDirect(path, nullptr);
    if (!direct.ok()) return direct.status();
    v1::SubmitJobRequest submit;
    submit.set_kind(kNoopKind);
    submit.set_queue_unserved(true);
    submit.set_queue_unserved(true);
    const TimePoint start = SteadyClock::now();
    for (int i = 0; i < config.history; ++i) {
      if (absl::StatusOr<v1::SubmitJobResponse> r = direct->queue->Submit(submit); !r.ok()) {
        return r.status();
      }
    }
    const double secs = Seconds(start, SteadyClock::now());
    Print(absl::StrFormat("[history] backlog: %d submissions in %.2f s (%.1f us each)",
                          config.history, secs, secs * 1e6 / config.history));
    direct->Close();
  }
  {
    OpenTimes times;
    absl::StatusOr<DirectQueue> direct = OpenDirect(path, &times);
    if (!direct.ok()) return direct.status();
    PrintOpen(absl::StrCat(config.history, " queued jobs:"), times);
    // Drain the backlog, timing each lease against the full ready set.
    static const std::vector<std::string> kKinds = {kNoopKind};
    std::vector<double> lease_us;
    lease_us.reserve(config.history);
    for (int i = 0; i < config.history; ++i) {
      const TimePoint t0 = SteadyClock::now();
      absl::StatusOr<std::optional<v1::Job>> leased =
          direct->queue->Lease("bench-history", kKinds, absl::ZeroDuration());
      if (!leased.ok()) return leased.status();
      if (!leased->has_value()) return absl::InternalError("the backlog ran dry");
      lease_us.push_back(Micros(t0, SteadyClock::now()));
      v1::CompleteRequest complete;
      complete.set_job_id((*leased)->id());
      complete.set_lease_epoch((*leased)->lease_epoch());
      if (absl::Status s = direct->queue->Complete(complete); !s.ok()) return s;
    }
    const Percentiles lease = Summarize(lease_us);
    Print(absl::StrFormat(
        "[history] %-30s lease %.1f us mean (p99 %.1f) over %d leases of a backlog of %d to 1",
        "draining the backlog:", lease.mean, lease.p99, config.history, config.history));
    direct->Close();
  }
  {
    // Open the database alone first, to see the tombstones the queue's compaction at open meets.
    const TimePoint t0 = SteadyClock::now();
    absl::StatusOr<std::unique_ptr<RocksDatabase>> database =
        RocksDatabase::Open(path, RocksDatabaseOptions());
    if (!database.ok()) return database.status();
    const TimePoint t1 = SteadyClock::now();
    const std::string before = QueueTableStats(database->get());
    BlobStore blobs(database->get(), Clock::Real());
    const TimePoint t2 = SteadyClock::now();
    absl::StatusOr<std::unique_ptr<JobQueue>> queue =
        JobQueue::Open(database->get(), &blobs, JobQueueOptions(), Clock::Real());
    if (!queue.ok()) return queue.status();
    const TimePoint t3 = SteadyClock::now();
    const std::string after = QueueTableStats(database->get());
    OpenTimes times;
    times.database_ms = Millis(t0, t1);
    times.queue_ms = Millis(t2, t3);
    PrintOpen(absl::StrCat(config.history, " drained (tombstones):"), times);
    Print(absl::StrFormat("[history] %-30s `queue` SST files: %s before JobQueue::Open, %s after",
                          "", before, after));
    absl::StatusOr<CycleTimes> cycles = MeasureCycles(queue->get(), config.cycles);
    if (!cycles.ok()) return cycles.status();
    PrintCycles(absl::StrCat(config.history, " drained, reopened:"), *cycles);
    queue->reset();
  }
  return absl::OkStatus();
}

// Scenario c: does a long history of finished jobs slow leasing or the restart?
absl::Status RunHistory(const Config& config) {
  Print(absl::StrFormat(
      "[history] RocksDatabase + JobQueue in process (no gRPC), WAL, fsync off; %d finished jobs "
      "vs none",
      config.history));
  // The empty database.
  absl::StatusOr<std::string> empty_dir = FreshDir(config.root, "history-empty");
  if (!empty_dir.ok()) return empty_dir.status();
  {
    absl::StatusOr<DirectQueue> created = OpenDirect(*empty_dir + "/db", nullptr);
    if (!created.ok()) return created.status();
    created->Close();
    OpenTimes times;
    absl::StatusOr<DirectQueue> reopened = OpenDirect(*empty_dir + "/db", &times);
    if (!reopened.ok()) return reopened.status();
    PrintOpen("empty database:", times);
    absl::StatusOr<CycleTimes> cycles = MeasureCycles(reopened->queue.get(), config.cycles);
    if (!cycles.ok()) return cycles.status();
    PrintCycles("empty database:", *cycles);
    reopened->Close();
  }

  // The database with a long history.
  absl::StatusOr<std::string> full_dir = FreshDir(config.root, "history-full");
  if (!full_dir.ok()) return full_dir.status();
  const std::string path = *full_dir + "/db";
  absl::StatusOr<DirectQueue> direct = OpenDirect(path, nullptr);
  if (!direct.ok()) return direct.status();
  {
    Stopwatch span;
    for (int i = 0; i < config.history; ++i) {
      if (absl::Status s = Cycle(direct->queue.get(), nullptr); !s.ok()) return s;
    }
    const TimePoint end = SteadyClock::now();
    const double secs = Seconds(span.start(), end);
    Print(absl::StrFormat(
        "[history] filling: %d submit+lease+complete cycles in %.2f s = %.0f jobs/s in process, "
        "one thread (%.1f us per job)",
        config.history, secs, config.history / secs, secs * 1e6 / config.history));
  }
  const std::string label = absl::StrCat(config.history, " finished jobs:");
  {
    absl::StatusOr<CycleTimes> cycles = MeasureCycles(direct->queue.get(), config.cycles);
    if (!cycles.ok()) return cycles.status();
    PrintCycles(label, *cycles);
  }
  direct->Close();
  Print(absl::StrFormat("[history] database of %d finished jobs: %.1f MiB on disk", config.history,
                        DirectoryBytes(path) / 1048576.0));
  for (int round = 1; round <= 2; ++round) {
    OpenTimes times;
    absl::StatusOr<DirectQueue> reopened = OpenDirect(path, &times);
    if (!reopened.ok()) return reopened.status();
    PrintOpen(round == 1 ? absl::StrCat(label, " (WAL replay)") : absl::StrCat(label, " (again)"),
              times);
    if (round == 2) {
      absl::StatusOr<CycleTimes> cycles = MeasureCycles(reopened->queue.get(), config.cycles);
      if (!cycles.ok()) return cycles.status();
      PrintCycles(absl::StrCat(config.history, " finished, reopened:"), *cycles);
    }
    reopened->Close();
  }
  return RunBacklog(config);
}

int Main(int argc, char** argv) {
  ParseFlags(argc, argv,
             "Benchmarks scanforge's job queue: throughput over gRPC, Watch latency and the cost "
             "of a long job history.\nUsage: jobs_bench [--jobs=N] [--workers=N] "
             "[--submitters=N] [--with_fsync] [--bench_dir=DIR]",
             {"bench/"});
  Config config;
  config.jobs = absl::GetFlag(FLAGS_jobs);
  config.workers = absl::GetFlag(FLAGS_workers);
  config.submitters = absl::GetFlag(FLAGS_submitters);
  config.heartbeats = absl::GetFlag(FLAGS_heartbeats);
  config.heartbeat_gap_ms = absl::GetFlag(FLAGS_heartbeat_gap_ms);
  config.history = absl::GetFlag(FLAGS_history);
  config.cycles = absl::GetFlag(FLAGS_cycles);
  if (config.jobs < 1 || config.workers < 1 || config.submitters < 1 || config.heartbeats < 1 ||
      config.heartbeat_gap_ms < 0 || config.history < 0 || config.cycles < 1 ||
      absl::GetFlag(FLAGS_sync_jobs) < 1) {
    std::fprintf(stderr,
                 "--jobs, --workers, --submitters, --heartbeats, --cycles, --sync_jobs "
                 "must be at least 1; --history and --heartbeat_gap_ms at least 0\n");
    return 2;
  }
  std::vector<std::string> scenarios =
      absl::StrSplit(absl::GetFlag(FLAGS_scenarios), ',', absl::SkipEmpty());
  for (const std::string& scenario : scenarios) {
    if (scenario != "throughput" && scenario != "latency" && scenario != "history") {
      std::fprintf(stderr, "--scenarios: unknown benchmark '%s' (throughput, latency, history)\n",
                   scenario.c_str());
      return 2;
    }
  }
  auto wanted = [&scenarios](absl::string_view name) {
    return std::find(scenarios.begin(), scenarios.end(), name) != scenarios.end();
  };

  if (const std::string log_file = absl::GetFlag(FLAGS_log_file); !log_file.empty()) {
    spdlog::set_default_logger(spdlog::basic_logger_mt("scanforge", log_file, /*truncate=*/true));
    spdlog::set_level(spdlog::level::info);
  } else {
    spdlog::set_level(spdlog::level::warn);
  }

  bool temporary = false;
  config.root = absl::GetFlag(FLAGS_bench_dir);
  if (config.root.empty()) {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "scanforge-bench-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      return 1;
    }
    config.root = pattern;
    temporary = true;
  }
  Print(absl::StrFormat("jobs_bench: data in %s%s; logs: %s", config.root,
                        temporary ? " (removed afterwards)" : "",
                        absl::GetFlag(FLAGS_log_file).empty()
                            ? "warnings only"
                            : absl::StrCat("info, to ", absl::GetFlag(FLAGS_log_file))));

  absl::Status status;
  if (wanted("throughput")) {
    status = RunThroughput(config, /*sync_writes=*/false, config.jobs);
    if (status.ok() && absl::GetFlag(FLAGS_with_fsync)) {
      status = RunThroughput(config, /*sync_writes=*/true, absl::GetFlag(FLAGS_sync_jobs));
    }
  }
  if (status.ok() && wanted("latency")) status = RunLatency(config);
  if (status.ok() && wanted("history")) status = RunHistory(config);

  if (temporary) {
    std::error_code error;
    std::filesystem::remove_all(config.root, error);
  }
  if (!status.ok()) {
    std::fprintf(stderr, "jobs_bench: %s\n", status.ToString().c_str());
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace scanforge

int main(int argc, char** argv) { return scanforge::Main(argc, argv); }
