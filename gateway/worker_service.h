#ifndef SCANFORGE_GATEWAY_WORKER_SERVICE_H_
#define SCANFORGE_GATEWAY_WORKER_SERVICE_H_

#include "common/rpc/auth.h"
#include "gateway/job_queue.h"
#include "scanforge/v1/worker.grpc.pb.h"

namespace scanforge {

// Internal: workers on other hosts lease and report jobs here. Worker tokens only.
class WorkerServiceImpl final : public v1::WorkerService::Service {
 public:
  WorkerServiceImpl(JobQueue* queue, const Authorizer* auth) : queue_(queue), auth_(auth) {}

  grpc::Status Lease(grpc::ServerContext* context, const v1::LeaseRequest* request,
                     v1::LeaseResponse* response) override;
  grpc::Status Heartbeat(grpc::ServerContext* context, const v1::HeartbeatRequest* request,
                         v1::HeartbeatResponse* response) override;
  grpc::Status Complete(grpc::ServerContext* context, const v1::CompleteRequest* request,
                        v1::CompleteResponse* response) override;
  grpc::Status Fail(grpc::ServerContext* context, const v1::FailRequest* request,
                    v1::FailResponse* response) override;

 private:
  JobQueue* queue_;
  const Authorizer* auth_;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_WORKER_SERVICE_H_
