#include "tools/cli/cleaning_client.h"

#include "common/cli/local_store_session.h"
#include "common/survey/survey_editor.h"
#include "scanforge/v1/survey_edit.grpc.pb.h"
#include "services/ground/adapter/ground_floor_source.h"
#include "tools/cli/connection.h"

namespace scanforge::cli {
namespace {

class Remote final : public CleaningClient {
 public:
  explicit Remote(Connection connection)
      : connection_(std::move(connection)),
        stub_(v1::SurveyEditService::NewStub(connection_.channel())) {}

  absl::StatusOr<v1::CleanRegionResponse> Clean(const v1::CleanRegionRequest& request) override {
    return Call(&v1::SurveyEditService::Stub::CleanRegion, request);
  }
  absl::StatusOr<v1::PreviewCleaningResponse> Preview(
      const v1::CleanRegionRequest& request) override {
    return Call(&v1::SurveyEditService::Stub::PreviewCleaning, request);
  }
  absl::StatusOr<v1::UndoCleaningResponse> Undo(const v1::UndoCleaningRequest& request) override {
    return Call(&v1::SurveyEditService::Stub::UndoCleaning, request);
  }
  absl::StatusOr<v1::ListCleaningsResponse> List(const v1::ListCleaningsRequest& request) override {
    return Call(&v1::SurveyEditService::Stub::ListCleanings, request);
  }

 private:
  template <typename Request, typename Response>
  absl::StatusOr<Response> Call(grpc::Status (v1::SurveyEditService::Stub::*method)(
                                    grpc::ClientContext*, const Request&, Response*),
                                const Request& request) {
    grpc::ClientContext context;
    connection_.PrepareUnary(&context);
    Response response;
    if (absl::Status s = connection_.Check((stub_.get()->*method)(&context, request, &response));
        !s.ok()) {
      return s;
    }
    return response;
  }

  Connection connection_;
  std::unique_ptr<v1::SurveyEditService::Stub> stub_;
};

class Local final : public CleaningClient {
 public:
  explicit Local(LocalStoreSession session)
      : session_(std::move(session)),
        editor_(session_.store.get(), GroundFloorSource(), Clock::Real()) {}

  absl::StatusOr<v1::CleanRegionResponse> Clean(const v1::CleanRegionRequest& request) override {
    return editor_.Clean(request);
  }
  absl::StatusOr<v1::PreviewCleaningResponse> Preview(
      const v1::CleanRegionRequest& request) override {
    return editor_.Preview(request);
  }
  absl::StatusOr<v1::UndoCleaningResponse> Undo(const v1::UndoCleaningRequest& request) override {
    return editor_.Undo(request);
  }
  absl::StatusOr<v1::ListCleaningsResponse> List(const v1::ListCleaningsRequest& request) override {
    return editor_.List(request);
  }

 private:
  LocalStoreSession session_;
  SurveyEditor editor_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<CleaningClient>> RemoteCleaningClient(
    const ConnectionFlags& connection) {
  absl::StatusOr<Connection> opened = Connection::FromFlags(connection);
  if (!opened.ok()) return opened.status();
  return std::make_unique<Remote>(*std::move(opened));
}

absl::StatusOr<std::unique_ptr<CleaningClient>> LocalCleaningClient(const std::string& data_dir) {
  absl::StatusOr<LocalStoreSession> session = LocalStoreSession::Open(data_dir);
  if (!session.ok()) return session.status();
  return std::make_unique<Local>(*std::move(session));
}

}  // namespace scanforge::cli
