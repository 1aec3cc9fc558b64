#ifndef SCANFORGE_WORKER_GRPC_JOB_BROKER_H_
#define SCANFORGE_WORKER_GRPC_JOB_BROKER_H_

#include <memory>

#include "common/jobs/job_broker.h"
#include "common/rpc/channel.h"
#include "scanforge/v1/worker.grpc.pb.h"

namespace scanforge {

// The broker of a worker on another host: the gateway's WorkerService. Every lease and heartbeat
// announces `rpc_address`, where the worker answers its services' interactive calls (empty: it
// answers none).
class GrpcJobBroker : public JobBroker {
 public:
  explicit GrpcJobBroker(GatewayChannel channel, std::string rpc_address = {})
      : channel_(std::move(channel)),
        stub_(v1::WorkerService::NewStub(channel_.channel())),
        rpc_address_(std::move(rpc_address)) {}

  absl::StatusOr<std::optional<v1::Job>> Lease(const std::string& worker_id,
                                               const std::vector<std::string>& kinds,
                                               absl::Duration wait) override;
  absl::StatusOr<v1::HeartbeatResponse> Heartbeat(const v1::HeartbeatRequest& request) override;
  absl::Status Complete(const v1::CompleteRequest& request) override;
  absl::Status Fail(const v1::FailRequest& request) override;

 private:
  GatewayChannel channel_;
  std::unique_ptr<v1::WorkerService::Stub> stub_;
  const std::string rpc_address_;
};

}  // namespace scanforge

#endif  // SCANFORGE_WORKER_GRPC_JOB_BROKER_H_
