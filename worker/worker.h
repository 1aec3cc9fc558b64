#ifndef SCANFORGE_WORKER_WORKER_H_
#define SCANFORGE_WORKER_WORKER_H_

#include <atomic>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "absl/synchronization/mutex.h"
#include "absl/synchronization/notification.h"
#include "absl/time/time.h"
#include "common/jobs/job_broker.h"
#include "common/jobs/service_registry.h"
#include "common/store/store.h"

namespace scanforge {

struct WorkerOptions {
  // Names this worker in leases and logs; each slot appends "/<slot>".
  std::string worker_id = "worker";
  std::vector<std::string> kinds;
  // Jobs run at once, each in its own lease loop.
  int concurrency = 1;
  absl::Duration lease_wait = absl::Seconds(5);
  absl::Duration heartbeat_interval = absl::Seconds(1);
  // Wait after a failed call to the broker before the next.
  absl::Duration retry_delay = absl::Seconds(1);
};

// Lease loops that pull jobs, run their handlers, heartbeat progress and report the outcome.
// Holds no state that matters: killed, its leases expire and the jobs run elsewhere.
class Worker {
 public:
  Worker(WorkerOptions options, const ServiceRegistry* registry, JobBroker* broker, Store* store)
      : options_(std::move(options)), registry_(registry), broker_(broker), store_(store) {}
  ~Worker();

  void Start();
  // Stops leasing. Running jobs get `grace` to finish; then they are asked to stop and their
  // leases are released back to the queue without using an attempt.
  void Stop(absl::Duration grace);

  int64_t jobs_finished() const { return jobs_finished_.load(); }

 private:
  void Loop(int slot);
  void Run(const v1::Job& job);
  void Report(JobContext& context, const absl::Status& status);

  const WorkerOptions options_;
  const ServiceRegistry* registry_;
  JobBroker* broker_;
  Store* store_;
  std::vector<std::thread> threads_;
  absl::Notification stopping_;
  std::atomic<int64_t> jobs_finished_{0};
  absl::Mutex mu_;
  std::set<JobContext*> running_ ABSL_GUARDED_BY(mu_);
};

}  // namespace scanforge

#endif  // SCANFORGE_WORKER_WORKER_H_
