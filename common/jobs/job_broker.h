#ifndef SCANFORGE_COMMON_JOBS_JOB_BROKER_H_
#define SCANFORGE_COMMON_JOBS_JOB_BROKER_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "scanforge/v1/jobs.pb.h"
#include "scanforge/v1/worker.pb.h"

namespace scanforge {

// How a worker reaches the job queue: over gRPC from another host, or directly in the gateway's
// process (the embedded `scanforge serve`).
class JobBroker {
 public:
  virtual ~JobBroker() = default;
  virtual absl::StatusOr<std::optional<v1::Job>> Lease(const std::string& worker_id,
                                                       const std::vector<std::string>& kinds,
                                                       absl::Duration wait) = 0;
  virtual absl::StatusOr<v1::HeartbeatResponse> Heartbeat(const v1::HeartbeatRequest& request) = 0;
  virtual absl::Status Complete(const v1::CompleteRequest& request) = 0;
  virtual absl::Status Fail(const v1::FailRequest& request) = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_JOBS_JOB_BROKER_H_
