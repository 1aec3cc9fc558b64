#include "worker/grpc_job_broker.h"

#include "common/rpc/status.h"

namespace scanforge {
namespace {

// Deadline of the short calls; a long poll gets its wait on top.
constexpr auto kCallTimeout = std::chrono::seconds(10);

}  // namespace

absl::StatusOr<std::optional<v1::Job>> GrpcJobBroker::Lease(const std::string& worker_id,
                                                            const std::vector<std::string>& kinds,
                                                            absl::Duration wait) {
  grpc::ClientContext context;
  channel_.Prepare(&context);
  context.set_deadline(std::chrono::system_clock::now() + kCallTimeout +
                       absl::ToChronoMilliseconds(wait));
  v1::LeaseRequest request;
  request.set_worker_id(worker_id);
  for (const std::string& kind : kinds) request.add_kinds(kind);
  request.set_wait_ms(static_cast<int32_t>(absl::ToInt64Milliseconds(wait)));
  request.set_rpc_address(rpc_address_);
  v1::LeaseResponse response;
  absl::Status status = FromGrpcStatus(stub_->Lease(&context, request, &response));
  if (!status.ok()) return status;
  if (!response.granted()) return std::nullopt;
  return std::move(*response.mutable_job());
}

absl::StatusOr<v1::HeartbeatResponse> GrpcJobBroker::Heartbeat(
    const v1::HeartbeatRequest& request) {
  grpc::ClientContext context;
  channel_.Prepare(&context);
  context.set_deadline(std::chrono::system_clock::now() + kCallTimeout);
  v1::HeartbeatRequest announced = request;
  announced.set_rpc_address(rpc_address_);
  v1::HeartbeatResponse response;
  absl::Status status = FromGrpcStatus(stub_->Heartbeat(&context, announced, &response));
  if (!status.ok()) return status;
  return response;
}

absl::Status GrpcJobBroker::Complete(const v1::CompleteRequest& request) {
  grpc::ClientContext context;
  channel_.Prepare(&context);
  context.set_deadline(std::chrono::system_clock::now() + kCallTimeout);
  v1::CompleteResponse response;
  return FromGrpcStatus(stub_->Complete(&context, request, &response));
}

absl::Status GrpcJobBroker::Fail(const v1::FailRequest& request) {
  grpc::ClientContext context;
  channel_.Prepare(&context);
  context.set_deadline(std::chrono::system_clock::now() + kCallTimeout);
  v1::FailResponse response;
  return FromGrpcStatus(stub_->Fail(&context, request, &response));
}

}  // namespace scanforge
