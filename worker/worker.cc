#include "worker/worker.h"

#include <exception>

#include "absl/strings/str_cat.h"
#include "spdlog/spdlog.h"

namespace scanforge {

Worker::~Worker() { Stop(absl::ZeroDuration()); }

void Worker::Start() {
  for (int slot = 0; slot < options_.concurrency; ++slot) {
    threads_.emplace_back([this, slot] { Loop(slot); });
  }
}

void Worker::Stop(absl::Duration grace) {
  if (!stopping_.HasBeenNotified()) stopping_.Notify();
  {
    absl::MutexLock lock(&mu_);
    auto idle = [this]() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) { return running_.empty(); };
    if (!mu_.AwaitWithTimeout(absl::Condition(&idle), grace)) {
      for (JobContext* context : running_) context->RequestStop(StopReason::kShutdown);
    }
  }
  for (std::thread& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
  threads_.clear();
}

void Worker::Loop(int slot) {
  const std::string worker_id = absl::StrCat(options_.worker_id, "/", slot);
  while (!stopping_.HasBeenNotified()) {
    absl::StatusOr<std::optional<v1::Job>> job =
        broker_->Lease(worker_id, options_.kinds, options_.lease_wait);
    if (!job.ok()) {
      if (stopping_.HasBeenNotified()) break;
      spdlog::warn("{}: lease failed: {}", worker_id, job.status().ToString());
      stopping_.WaitForNotificationWithTimeout(options_.retry_delay);
      continue;
    }
    if (!job->has_value()) continue;
    if (stopping_.HasBeenNotified()) {
      // Granted while Stop was already waiting: give it straight back.
      v1::FailRequest release;
      release.set_job_id((*job)->id());
      release.set_lease_epoch((*job)->lease_epoch());
      release.set_error("worker shutting down");
      release.set_release(true);
      broker_->Fail(release).IgnoreError();
      break;
    }
    Run(**job);
  }
}

void Worker::Run(const v1::Job& job) {
  JobContext context(job, store_);
  {
    absl::MutexLock lock(&mu_);
    running_.insert(&context);
  }
  spdlog::info("[job {}] started kind={} attempt={}", job.id(), job.kind(), job.attempt());

  absl::Notification done;
  std::thread heartbeat([&] {
    while (!done.WaitForNotificationWithTimeout(options_.heartbeat_interval)) {
      v1::HeartbeatRequest request;
      request.set_job_id(job.id());
      request.set_lease_epoch(job.lease_epoch());
      // The slot's id, as granted: keeps the slot live in the gateway while it runs a long job.
      request.set_worker_id(job.worker_id());
      *request.mutable_progress() = context.progress();
      absl::StatusOr<v1::HeartbeatResponse> reply = broker_->Heartbeat(request);
      if (!reply.ok()) {
        spdlog::warn("[job {}] heartbeat failed: {}", job.id(), reply.status().ToString());
        continue;
      }
      if (reply->cancelled()) {
        spdlog::info("[job {}] cancelled; stopping", job.id());
        context.RequestStop(StopReason::kCancelled);
      } else if (reply->lease_lost()) {
        spdlog::warn("[job {}] lease lost; stopping", job.id());
        context.RequestStop(StopReason::kLeaseLost);
      }
    }
  });

  absl::Status status;
  const JobHandler* handler = registry_->Find(job.kind());
  if (handler == nullptr) {
    status = absl::UnimplementedError(absl::StrCat("no handler for job kind ", job.kind()));
  } else {
    try {
      status = (*handler)(context);
    } catch (const std::exception& e) {
      status = absl::InternalError(absl::StrCat("handler threw: ", e.what()));
    }
  }
  done.Notify();
  heartbeat.join();
  Report(context, status);
  {
    absl::MutexLock lock(&mu_);
    running_.erase(&context);
  }
  jobs_finished_.fetch_add(1);
}

void Worker::Report(JobContext& context, const absl::Status& status) {
  const v1::Job& job = context.job();
  switch (context.stop_reason()) {
    case StopReason::kCancelled:
    case StopReason::kLeaseLost:
      // The gateway has already moved on; nothing this attempt says would be accepted.
      return;
    case StopReason::kShutdown:
      if (!status.ok()) {
        v1::FailRequest release;
        release.set_job_id(job.id());
        release.set_lease_epoch(job.lease_epoch());
        release.set_error("worker shutting down");
        release.set_release(true);
        if (absl::Status s = broker_->Fail(release); !s.ok()) {
          spdlog::warn("[job {}] release failed: {}", job.id(), s.ToString());
        }
        return;
      }
      break;
    case StopReason::kNone:
      break;
  }
  if (status.ok()) {
    v1::CompleteRequest request;
    request.set_job_id(job.id());
    request.set_lease_epoch(job.lease_epoch());
    for (const v1::ResultRef& ref : context.results()) *request.add_results() = ref;
    for (const v1::StoreWrite& write : context.commit_writes()) *request.add_writes() = write;
    if (absl::Status s = broker_->Complete(request); !s.ok()) {
      spdlog::warn("[job {}] completion refused: {}", job.id(), s.ToString());
    } else {
      spdlog::info("[job {}] succeeded", job.id());
    }
    return;
  }
  spdlog::warn("[job {}] failed: {}", job.id(), status.ToString());
  v1::FailRequest request;
  request.set_job_id(job.id());
  request.set_lease_epoch(job.lease_epoch());
  request.set_error(status.ToString());
  *request.mutable_error_detail() = context.error_detail();
  request.set_retryable(IsRetryable(status));
  if (absl::Status s = broker_->Fail(request); !s.ok()) {
    spdlog::warn("[job {}] failure report refused: {}", job.id(), s.ToString());
  }
}

}  // namespace scanforge
