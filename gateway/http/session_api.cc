// POST /api/session (sign in with a token), GET /api/session (who am I), DELETE (sign out).
#include "absl/strings/str_cat.h"
#include "gateway/http/api_context.h"
#include "gateway/http/http_reply.h"
#include "google/protobuf/struct.pb.h"

namespace scanforge::http {
namespace {

std::string SessionJson(const Session& session) {
  return absl::StrCat("{\"role\": ", JsonQuote(RoleName(session.role)),
                      ", \"csrf_token\": ", JsonQuote(session.csrf), "}");
}

}  // namespace

httplib::Server::Handler Authorized(ApiContext& api, Role needed, ApiHandler handler) {
  return [&api, needed, handler = std::move(handler)](const httplib::Request& request,
                                                      httplib::Response& response) {
    absl::StatusOr<Role> role = api.auth->Check(request, needed);
    if (!role.ok()) return ReplyError(response, role.status());
    handler(request, response);
  };
}

void RegisterSessionApi(httplib::Server& server, ApiContext& api) {
  server.Post("/api/session", [&api](const httplib::Request& request, httplib::Response& response) {
    google::protobuf::Struct body;
    if (absl::Status s = ParseBody(request, &body); !s.ok()) return ReplyError(response, s);
    auto token = body.fields().find("token");
    if (token == body.fields().end() || token->second.string_value().empty()) {
      return ReplyError(response, absl::InvalidArgumentError("token: required"));
    }
    absl::StatusOr<Session> session = api.auth->SignIn(token->second.string_value());
    if (!session.ok()) return ReplyError(response, session.status());
    response.set_header("Set-Cookie", HttpAuth::SessionCookie(*session));
    ReplyJson(response, SessionJson(*session));
  });
  server.Get("/api/session", [&api](const httplib::Request& request, httplib::Response& response) {
    std::optional<Session> session = api.auth->SessionOf(request);
    if (!session.has_value()) {
      return ReplyError(response, absl::UnauthenticatedError("not signed in"));
    }
    ReplyJson(response, SessionJson(*session));
  });
  server.Delete("/api/session",
                [&api](const httplib::Request& request, httplib::Response& response) {
                  api.auth->SignOut(request);
                  response.set_header("Set-Cookie", HttpAuth::ClearedCookie());
                  ReplyJson(response, "{}");
                });
}

}  // namespace scanforge::http
