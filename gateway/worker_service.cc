#include "gateway/worker_service.h"

#include <vector>

#include "common/rpc/status.h"
#include "spdlog/spdlog.h"

namespace scanforge {

grpc::Status WorkerServiceImpl::Lease(grpc::ServerContext* context, const v1::LeaseRequest* request,
                                      v1::LeaseResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kWorker); !s.ok()) return ToGrpcStatus(s);
  std::vector<std::string> kinds(request->kinds().begin(), request->kinds().end());
  // Never hold the call past the client's own deadline.
  absl::Duration wait = absl::Milliseconds(request->wait_ms());
  wait = std::min(wait, absl::FromChrono(context->deadline() - std::chrono::system_clock::now()) -
                            absl::Milliseconds(50));
  absl::StatusOr<std::optional<v1::Job>> job = queue_->Lease(
      request->worker_id(), kinds, std::max(wait, absl::ZeroDuration()), request->rpc_address());
  if (!job.ok()) return ToGrpcStatus(job.status());
  if (job->has_value() && context->IsCancelled()) {
    // The worker went away during its long poll; hand the job straight back rather than let
    // it wait out a lease nobody holds.
    v1::FailRequest release;
    release.set_job_id((*job)->id());
    release.set_lease_epoch((*job)->lease_epoch());
    release.set_error("worker disconnected before the lease reached it");
    release.set_release(true);
    return ToGrpcStatus(queue_->Fail(release));
  }
  if (job->has_value()) {
    response->set_granted(true);
    *response->mutable_job() = **job;
    spdlog::info("[job {}] leased by {} (attempt {}, epoch {})", (*job)->id(), request->worker_id(),
                 (*job)->attempt(), (*job)->lease_epoch());
  }
  return grpc::Status::OK;
}

grpc::Status WorkerServiceImpl::Heartbeat(grpc::ServerContext* context,
                                          const v1::HeartbeatRequest* request,
                                          v1::HeartbeatResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kWorker); !s.ok()) return ToGrpcStatus(s);
  absl::StatusOr<v1::HeartbeatResponse> result = queue_->Heartbeat(*request);
  if (!result.ok()) return ToGrpcStatus(result.status());
  *response = *std::move(result);
  return grpc::Status::OK;
}

grpc::Status WorkerServiceImpl::Complete(grpc::ServerContext* context,
                                         const v1::CompleteRequest* request,
                                         v1::CompleteResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kWorker); !s.ok()) return ToGrpcStatus(s);
  absl::Status status = queue_->Complete(*request);
  if (status.ok()) {
    spdlog::info("[job {}] succeeded with {} result(s)", request->job_id(),
                 request->results_size());
  } else {
    spdlog::warn("[job {}] completion refused: {}", request->job_id(), status.ToString());
  }
  return ToGrpcStatus(status);
}

grpc::Status WorkerServiceImpl::Fail(grpc::ServerContext* context, const v1::FailRequest* request,
                                     v1::FailResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kWorker); !s.ok()) return ToGrpcStatus(s);
  absl::Status status = queue_->Fail(*request);
  if (status.ok()) {
    spdlog::info("[job {}] attempt {}: {}", request->job_id(),
                 request->release() ? "released" : "failed", request->error());
  }
  return ToGrpcStatus(status);
}

}  // namespace scanforge
