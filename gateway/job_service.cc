#include "gateway/job_service.h"

#include "common/rpc/status.h"
#include "spdlog/spdlog.h"

namespace scanforge {
namespace {

// How often a Watch stream with nothing to send checks whether its client went away.
constexpr absl::Duration kWatchPoll = absl::Milliseconds(250);

template <typename T>
grpc::Status Reply(absl::StatusOr<T> result, T* response) {
  if (!result.ok()) return ToGrpcStatus(result.status());
  *response = *std::move(result);
  return grpc::Status::OK;
}

}  // namespace

grpc::Status JobServiceImpl::Submit(grpc::ServerContext* context,
                                    const v1::SubmitJobRequest* request,
                                    v1::SubmitJobResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kOperator); !s.ok()) return ToGrpcStatus(s);
  absl::StatusOr<v1::SubmitJobResponse> result = queue_->Submit(*request);
  if (result.ok() && !result->deduplicated()) {
    spdlog::info("[job {}] submitted kind={} survey={}", result->job().id(), request->kind(),
                 request->survey_id());
  }
  return Reply(std::move(result), response);
}

grpc::Status JobServiceImpl::Get(grpc::ServerContext* context, const v1::GetJobRequest* request,
                                 v1::Job* response) {
  if (absl::Status s = auth_->Check(context, Role::kViewer); !s.ok()) return ToGrpcStatus(s);
  return Reply(queue_->Get(request->id()), response);
}

grpc::Status JobServiceImpl::List(grpc::ServerContext* context, const v1::ListJobsRequest* request,
                                  v1::ListJobsResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kViewer); !s.ok()) return ToGrpcStatus(s);
  return Reply(queue_->List(*request), response);
}

grpc::Status JobServiceImpl::Watch(grpc::ServerContext* context,
                                   const v1::WatchJobsRequest* request,
                                   grpc::ServerWriter<v1::JobEvent>* writer) {
  if (absl::Status s = auth_->Check(context, Role::kViewer); !s.ok()) return ToGrpcStatus(s);
  // Subscribe before reading the current state, so no change falls between the two.
  std::unique_ptr<JobWatch> watch = queue_->Watch(request->job_id());
  if (!request->job_id().empty()) {
    absl::StatusOr<v1::Job> job = queue_->Get(request->job_id());
    if (!job.ok()) return ToGrpcStatus(job.status());
    v1::JobEvent first;
    *first.mutable_job() = *job;
    first.set_time_ms(absl::ToUnixMillis(absl::Now()));
    if (!writer->Write(first)) return grpc::Status::OK;
    if (IsTerminal(job->state())) return grpc::Status::OK;
  }
  while (!context->IsCancelled()) {
    absl::StatusOr<std::optional<v1::JobEvent>> event = watch->Next(kWatchPoll);
    if (!event.ok()) return ToGrpcStatus(event.status());
    if (!event->has_value()) continue;
    if (!writer->Write(**event)) return grpc::Status::OK;
    // A watch of one job ends with its outcome.
    if (!request->job_id().empty() && IsTerminal((*event)->job().state())) break;
  }
  return grpc::Status::OK;
}

grpc::Status JobServiceImpl::Cancel(grpc::ServerContext* context,
                                    const v1::CancelJobRequest* request, v1::Job* response) {
  if (absl::Status s = auth_->Check(context, Role::kOperator); !s.ok()) return ToGrpcStatus(s);
  absl::StatusOr<v1::Job> result = queue_->Cancel(request->id());
  if (result.ok()) spdlog::info("[job {}] cancelled", request->id());
  return Reply(std::move(result), response);
}

}  // namespace scanforge
