#ifndef SCANFORGE_GATEWAY_SURVEY_EDIT_SERVICE_H_
#define SCANFORGE_GATEWAY_SURVEY_EDIT_SERVICE_H_

#include "common/rpc/auth.h"
#include "common/survey/survey_editor.h"
#include "scanforge/v1/survey_edit.grpc.pb.h"

namespace scanforge {

// Job-free edits of surveys (cleaning records), answered by the gateway on its own store: the
// operator role writes, the viewer role lists.
class SurveyEditServiceImpl final : public v1::SurveyEditService::Service {
 public:
  SurveyEditServiceImpl(SurveyEditor* editor, const Authorizer* auth)
      : editor_(editor), auth_(auth) {}

  grpc::Status CleanRegion(grpc::ServerContext* context, const v1::CleanRegionRequest* request,
                           v1::CleanRegionResponse* response) override;
  grpc::Status PreviewCleaning(grpc::ServerContext* context, const v1::CleanRegionRequest* request,
                               v1::PreviewCleaningResponse* response) override;
  grpc::Status UndoCleaning(grpc::ServerContext* context, const v1::UndoCleaningRequest* request,
                            v1::UndoCleaningResponse* response) override;
  grpc::Status ListCleanings(grpc::ServerContext* context, const v1::ListCleaningsRequest* request,
                             v1::ListCleaningsResponse* response) override;

 private:
  SurveyEditor* editor_;
  const Authorizer* auth_;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_SURVEY_EDIT_SERVICE_H_
