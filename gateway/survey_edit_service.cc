#include "gateway/survey_edit_service.h"

#include "common/rpc/status.h"
#include "spdlog/spdlog.h"

namespace scanforge {
namespace {

// Runs `edit` for a caller with `role`, its result into `response`.
template <typename Response, typename Edit>
grpc::Status Answer(const Authorizer* auth, grpc::ServerContext* context, Role role,
                    Response* response, Edit edit) {
  if (absl::Status s = auth->Check(context, role); !s.ok()) return ToGrpcStatus(s);
  absl::StatusOr<Response> result = edit();
  if (!result.ok()) return ToGrpcStatus(result.status());
  *response = *std::move(result);
  return grpc::Status::OK;
}

}  // namespace

grpc::Status SurveyEditServiceImpl::CleanRegion(grpc::ServerContext* context,
                                                const v1::CleanRegionRequest* request,
                                                v1::CleanRegionResponse* response) {
  return Answer(auth_, context, Role::kOperator, response, [&] {
    absl::StatusOr<v1::CleanRegionResponse> result = editor_->Clean(*request);
    if (result.ok()) {
      spdlog::info("survey {}: cleaning {} (version {}), {} points changed", request->survey_id(),
                   result->record().id(), result->record().version(),
                   result->count().points_changed());
    }
    return result;
  });
}

grpc::Status SurveyEditServiceImpl::PreviewCleaning(grpc::ServerContext* context,
                                                    const v1::CleanRegionRequest* request,
                                                    v1::PreviewCleaningResponse* response) {
  // Writes nothing, but draws on a region of the survey as a cleaning would: a viewer may ask.
  return Answer(auth_, context, Role::kViewer, response,
                [&] { return editor_->Preview(*request); });
}

grpc::Status SurveyEditServiceImpl::UndoCleaning(grpc::ServerContext* context,
                                                 const v1::UndoCleaningRequest* request,
                                                 v1::UndoCleaningResponse* response) {
  return Answer(auth_, context, Role::kOperator, response, [&] {
    absl::StatusOr<v1::UndoCleaningResponse> result = editor_->Undo(*request);
    if (result.ok()) {
      spdlog::info("survey {}: cleaning {} undone (version {})", request->survey_id(),
                   result->record().id(), result->record().version());
    }
    return result;
  });
}

grpc::Status SurveyEditServiceImpl::ListCleanings(grpc::ServerContext* context,
                                                  const v1::ListCleaningsRequest* request,
                                                  v1::ListCleaningsResponse* response) {
  return Answer(auth_, context, Role::kViewer, response, [&] { return editor_->List(*request); });
}

}  // namespace scanforge
