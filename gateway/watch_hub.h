#ifndef SCANFORGE_GATEWAY_WATCH_HUB_H_
#define SCANFORGE_GATEWAY_WATCH_HUB_H_

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "scanforge/v1/jobs.pb.h"

namespace scanforge {

class WatchHub;

// One Watch stream's queue of job events.
class JobWatch {
 public:
  ~JobWatch();
  JobWatch(const JobWatch&) = delete;
  JobWatch& operator=(const JobWatch&) = delete;

  // The next event, or nullopt after `timeout`. RESOURCE_EXHAUSTED once the watcher fell so
  // far behind that events were dropped; CANCELLED once the hub shut down.
  absl::StatusOr<std::optional<v1::JobEvent>> Next(absl::Duration timeout);

 private:
  friend class WatchHub;
  JobWatch(WatchHub* hub, std::string job_id, size_t backlog)
      : hub_(hub), job_id_(std::move(job_id)), backlog_(backlog) {}
  void Push(const v1::JobEvent& event);
  void Close(absl::Status status);

  WatchHub* hub_;
  const std::string job_id_;  // empty: all jobs
  const size_t backlog_;
  absl::Mutex mu_;
  std::deque<v1::JobEvent> events_ ABSL_GUARDED_BY(mu_);
  absl::Status closed_ ABSL_GUARDED_BY(mu_);
};

// Fans every job change out to the watches that asked for it.
class WatchHub {
 public:
  explicit WatchHub(size_t backlog) : backlog_(backlog) {}
  ~WatchHub();

  std::unique_ptr<JobWatch> Subscribe(std::string job_id);
  void Publish(const v1::Job& job, int64_t time_ms);
  // Ends every watch; later subscriptions end at once.
  void Shutdown();

 private:
  friend class JobWatch;
  void Unsubscribe(JobWatch* watch);

  const size_t backlog_;
  absl::Mutex mu_;
  std::vector<JobWatch*> watches_ ABSL_GUARDED_BY(mu_);
  bool shut_down_ ABSL_GUARDED_BY(mu_) = false;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_WATCH_HUB_H_
