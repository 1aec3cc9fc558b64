// DataService.Upload over HTTP, in resumable chunks: POST /api/uploads opens one (an
// UploadHeader: name, size_bytes, sha256_hex, media_type), GET /api/uploads/ID says how many
// bytes the gateway has, PUT /api/uploads/ID?offset=N stores the body's bytes from N on; the
// reply to the last one carries the blob.
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "common/store/proto_convert.h"
#include "gateway/http/api_context.h"
#include "gateway/http/http_reply.h"

namespace scanforge::http {
namespace {

void ReplyState(httplib::Response& response, const absl::StatusOr<UploadState>& state) {
  if (!state.ok()) return ReplyError(response, state.status());
  ReplyJson(
      response,
      absl::StrCat("{\"upload_id\": ", JsonQuote(state->upload_id),
                   ", \"name\": ", JsonQuote(state->header.name()), ", \"size_bytes\": ",
                   state->header.size_bytes(), ", \"received\": ", state->received, ", \"blob\": ",
                   state->blob.has_value() ? MessageJson(ToProto(*state->blob)) : "null", "}"));
}

}  // namespace

void RegisterUploadApi(httplib::Server& server, ApiContext& api) {
  server.Post(
      "/api/uploads", Authorized(api, Role::kOperator, [&api](const auto& request, auto& response) {
        v1::UploadHeader header;
        if (absl::Status s = ParseBody(request, &header); !s.ok()) {
          return ReplyError(response, s);
        }
        if (!header.job_id().empty()) {
          return ReplyError(
              response, absl::InvalidArgumentError("job_id: deliverables are not uploaded here"));
        }
        ReplyState(response, api.uploads->Open(header));
      }));
  server.Get(R"(/api/uploads/([A-Za-z0-9]+))",
             Authorized(api, Role::kOperator, [&api](const auto& request, auto& response) {
               ReplyState(response, api.uploads->State(request.matches[1]));
             }));
  server.Put(R"(/api/uploads/([A-Za-z0-9]+))",
             Authorized(api, Role::kOperator, [&api](const auto& request, auto& response) {
               int64_t offset = 0;
               if (!absl::SimpleAtoi(request.get_param_value("offset"), &offset)) {
                 return ReplyError(response,
                                   absl::InvalidArgumentError("offset: required, a byte offset"));
               }
               ReplyState(response, api.uploads->Append(request.matches[1], offset, request.body));
             }));
}

}  // namespace scanforge::http
