#ifndef SCANFORGE_GATEWAY_LOCAL_JOB_BROKER_H_
#define SCANFORGE_GATEWAY_LOCAL_JOB_BROKER_H_

#include "common/jobs/job_broker.h"
#include "gateway/job_queue.h"

namespace scanforge {

// The broker of in-process workers: calls the queue directly.
class LocalJobBroker : public JobBroker {
 public:
  explicit LocalJobBroker(JobQueue* queue) : queue_(queue) {}

  absl::StatusOr<std::optional<v1::Job>> Lease(const std::string& worker_id,
                                               const std::vector<std::string>& kinds,
                                               absl::Duration wait) override {
    return queue_->Lease(worker_id, kinds, wait);
  }
  absl::StatusOr<v1::HeartbeatResponse> Heartbeat(const v1::HeartbeatRequest& request) override {
    return queue_->Heartbeat(request);
  }
  absl::Status Complete(const v1::CompleteRequest& request) override {
    return queue_->Complete(request);
  }
  absl::Status Fail(const v1::FailRequest& request) override { return queue_->Fail(request); }

 private:
  JobQueue* queue_;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_LOCAL_JOB_BROKER_H_
