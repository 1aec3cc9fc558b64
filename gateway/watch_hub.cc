#include "gateway/watch_hub.h"

#include <algorithm>

namespace scanforge {

JobWatch::~JobWatch() { hub_->Unsubscribe(this); }

absl::StatusOr<std::optional<v1::JobEvent>> JobWatch::Next(absl::Duration timeout) {
  absl::MutexLock lock(&mu_);
  auto ready = [this]()
                   ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) { return !events_.empty() || !closed_.ok(); };
  mu_.AwaitWithTimeout(absl::Condition(&ready), timeout);
  if (!events_.empty()) {
    v1::JobEvent event = std::move(events_.front());
    events_.pop_front();
    return event;
  }
  if (!closed_.ok()) return closed_;
  return std::nullopt;
}

void JobWatch::Push(const v1::JobEvent& event) {
  absl::MutexLock lock(&mu_);
  if (!closed_.ok()) return;
  if (events_.size() >= backlog_) {
    closed_ = absl::ResourceExhaustedError(
        "watch fell too far behind the job events; watch again to resume");
    events_.clear();
    return;
  }
  events_.push_back(event);
}

void JobWatch::Close(absl::Status status) {
  absl::MutexLock lock(&mu_);
  if (closed_.ok()) closed_ = std::move(status);
}

WatchHub::~WatchHub() { Shutdown(); }

std::unique_ptr<JobWatch> WatchHub::Subscribe(std::string job_id) {
  std::unique_ptr<JobWatch> watch(new JobWatch(this, std::move(job_id), backlog_));
  absl::MutexLock lock(&mu_);
  if (shut_down_) {
    watch->Close(absl::CancelledError("the gateway is shutting down"));
  } else {
    watches_.push_back(watch.get());
  }
  return watch;
}

void WatchHub::Publish(const v1::Job& job, int64_t time_ms) {
  v1::JobEvent event;
  *event.mutable_job() = job;
  event.set_time_ms(time_ms);
  absl::MutexLock lock(&mu_);
  for (JobWatch* watch : watches_) {
    if (watch->job_id_.empty() || watch->job_id_ == job.id()) watch->Push(event);
  }
}

void WatchHub::Shutdown() {
  absl::MutexLock lock(&mu_);
  shut_down_ = true;
  for (JobWatch* watch : watches_)
    watch->Close(absl::CancelledError("the gateway is shutting down"));
}

void WatchHub::Unsubscribe(JobWatch* watch) {
  absl::MutexLock lock(&mu_);
  watches_.erase(std::remove(watches_.begin(), watches_.end(), watch), watches_.end());
}

}  // namespace scanforge
