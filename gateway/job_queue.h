#ifndef SCANFORGE_GATEWAY_JOB_QUEUE_H_
#define SCANFORGE_GATEWAY_JOB_QUEUE_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "absl/types/span.h"
#include "common/store/blob_store.h"
#include "common/store/fence_gate.h"
#include "common/store/rocks_database.h"
#include "common/util/clock.h"
#include "gateway/watch_hub.h"
#include "gateway/worker_roster.h"
#include "scanforge/v1/jobs.pb.h"
#include "scanforge/v1/worker.pb.h"

namespace scanforge {

struct JobQueueOptions {
  // Attempts of a job that does not set its own max_attempts.
  int default_max_attempts = 3;
  // A lease lasts this long past its grant or last heartbeat.
  int64_t lease_ms = 10'000;
  // Retry n waits min(backoff_initial_ms * 2^(n-1), backoff_max_ms).
  int64_t backoff_initial_ms = 1'000;
  int64_t backoff_max_ms = 60'000;
  // Events a Watch may fall behind before it is ended.
  size_t watch_backlog = 10'000;
  // A worker counts as serving its kinds this long after its last lease call or heartbeat.
  // 0: 3 x lease_ms.
  int64_t worker_liveness_ms = 0;
  // The kinds this deployment has handlers for, so that a typo is told apart from a kind whose
  // workers are all down. Empty: no list.
  std::vector<std::string> known_kinds;
};

// Told that `kind` became served (a live worker announced it) or unserved.
using ServedListener = std::function<void(const std::string& kind, bool served)>;

// The durable job queue: at-least-once delivery with leases, priorities, dependencies, retries
// with backoff, idempotent submission and cancellation.
//
// Every job record lives in the `jobs` column family; the ids of unfinished jobs also live in
// `queue`, so a restart reads back only those. The ordering structures (ready jobs by priority,
// backoffs, lease deadlines) are kept in memory and rebuilt on open, so leasing never seeks
// through RocksDB, however many finished jobs and tombstones lie there. Each change is written to
// RocksDB (WAL) before it becomes visible in memory or to watchers.
//
// Each lease carries an epoch, the job's fencing token. Heartbeat, Complete, Fail and every store
// write (WithFence) name it, and are refused once the lease has expired, been re-granted or the
// job cancelled.
//
// A worker announces its kinds with every lease call (see WorkerRoster). Submit refuses a kind no
// live worker serves unless asked to queue it anyway, and a QUEUED job of such a kind shows why
// it waits.
class JobQueue : public FenceGate {
 public:
  static absl::StatusOr<std::unique_ptr<JobQueue>> Open(RocksDatabase* database, BlobStore* blobs,
                                                        const JobQueueOptions& options,
                                                        Clock* clock);
  ~JobQueue() override;

  absl::StatusOr<v1::SubmitJobResponse> Submit(const v1::SubmitJobRequest& request);
  absl::StatusOr<v1::Job> Get(absl::string_view job_id);
  // Newest first.
  absl::StatusOr<v1::ListJobsResponse> List(const v1::ListJobsRequest& request);
  absl::StatusOr<v1::Job> Cancel(absl::string_view job_id);

  // The best ready job among `kinds` (highest priority, then oldest), waiting up to `wait` for
  // one. nullopt when none came. `rpc_address`: where the worker answers interactive calls
  // (LeaseRequest.rpc_address; in-process workers have none).
  absl::StatusOr<std::optional<v1::Job>> Lease(absl::string_view worker_id,
                                               absl::Span<const std::string> kinds,
                                               absl::Duration wait,
                                               absl::string_view rpc_address = {});
  absl::StatusOr<v1::HeartbeatResponse> Heartbeat(const v1::HeartbeatRequest& request);
  absl::Status Complete(const v1::CompleteRequest& request);
  absl::Status Fail(const v1::FailRequest& request);

  // Puts the jobs whose leases ran out back in the queue (or fails them after their last
  // attempt), and notices workers gone silent. Returns how many leases expired. The gateway calls
  // it periodically.
  absl::StatusOr<int> ExpireLeases();

  // `listener` (null: none) is told of every later change of a kind's served state, and at once
  // of each known kind's and each served kind's state now.
  void SetServedListener(ServedListener listener);

  absl::Status WithFence(const Fence& fence, absl::FunctionRef<absl::Status()> write) override;

  std::unique_ptr<JobWatch> Watch(std::string job_id);
  // Wakes long-polling leases and ends watches.
  void Shutdown();

  size_t active_jobs();
  // The workers heard from, for the gateway to find where interactive calls go.
  WorkerRoster& roster() { return roster_; }

 private:
  struct LeaseFence {
    explicit LeaseFence(uint64_t e) : epoch(e) {}
    absl::Mutex mu;
    const uint64_t epoch;
    bool valid ABSL_GUARDED_BY(mu) = true;
  };
  struct ActiveJob {
    v1::Job job;
    int pending_deps = 0;
    std::vector<std::string> dependents;
    std::shared_ptr<LeaseFence> fence;  // while RUNNING
  };
  using ReadyKey = std::pair<int32_t, std::string>;  // (-priority, id)

  JobQueue(RocksDatabase* database, BlobStore* blobs, const JobQueueOptions& options, Clock* clock);
  absl::Status Recover();

  // Writes `updates` (and `batch`) to RocksDB, then applies them in memory and publishes them.
  absl::Status Commit(std::vector<v1::Job> updates, rocksdb::WriteBatch* batch)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  void Apply(const v1::Job& job) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  void Unindex(ActiveJob& entry) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  void Index(ActiveJob& entry) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  // Appends to `updates` the failure of every job waiting on `job_id`, transitively.
  void FailDependents(const std::string& job_id, const std::string& why,
                      std::vector<v1::Job>* updates) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  // The job after a failed attempt: back to the queue with backoff, or FAILED.
  v1::Job AfterFailure(const v1::Job& job, const std::string& error, bool retryable, bool release);
  // The active entry holding lease `epoch` of `job_id`, or FAILED_PRECONDITION.
  absl::StatusOr<ActiveJob*> CurrentLease(absl::string_view job_id, uint64_t epoch)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  absl::StatusOr<std::optional<v1::Job>> LoadJob(absl::string_view job_id);
  void PromoteDue(int64_t now) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  int64_t Backoff(int attempt) const;
  absl::StatusOr<int> ExpireRunningLeases();
  // Heartbeat's part under mu_. Sets `worker_id` (if empty) and `kind` from a current lease.
  absl::StatusOr<v1::HeartbeatResponse> ExtendLease(const v1::HeartbeatRequest& request,
                                                    std::string* worker_id, std::string* kind);

  // OK when a live worker serves the request's kind or it asks to be queued anyway.
  absl::Status CheckServed(const v1::SubmitJobRequest& request);
  // Compares the served kinds with those last seen; on a change, publishes every QUEUED job of
  // a changed kind (its `waiting` changed) and tells the listener.
  void RefreshServed() ABSL_LOCKS_EXCLUDED(mu_, served_mu_);
  // `job` as readers see it, with `waiting` filled in.
  v1::Job Shown(v1::Job job) const ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  RocksDatabase* const database_;
  BlobStore* const blobs_;
  const JobQueueOptions options_;
  Clock* const clock_;
  WatchHub hub_;
  WorkerRoster roster_;

  // Serializes RefreshServed, so the listener hears the changes in order. Taken before mu_.
  absl::Mutex served_mu_ ABSL_ACQUIRED_BEFORE(mu_);
  ServedListener listener_ ABSL_GUARDED_BY(served_mu_);

  absl::Mutex mu_;
  absl::CondVar work_ready_;
  bool shut_down_ ABSL_GUARDED_BY(mu_) = false;
  absl::flat_hash_map<std::string, ActiveJob> active_ ABSL_GUARDED_BY(mu_);
  absl::flat_hash_map<std::string, std::set<ReadyKey>> ready_ ABSL_GUARDED_BY(mu_);
  std::set<std::pair<int64_t, std::string>> delayed_ ABSL_GUARDED_BY(mu_);
  std::set<std::pair<int64_t, std::string>> running_ ABSL_GUARDED_BY(mu_);
  // The served kinds as of the last RefreshServed.
  std::set<std::string> served_ ABSL_GUARDED_BY(mu_);
};

bool IsTerminal(v1::JobState state);

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_JOB_QUEUE_H_
