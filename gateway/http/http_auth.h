#ifndef SCANFORGE_GATEWAY_HTTP_HTTP_AUTH_H_
#define SCANFORGE_GATEWAY_HTTP_HTTP_AUTH_H_

#include <httplib.h>

#include <optional>
#include <string>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "common/rpc/auth.h"

namespace scanforge::http {

// A browser signed in with a token. The token itself is not kept: the session holds its role.
struct Session {
  std::string id;    // the HTTP-only cookie's value
  std::string csrf;  // the X-CSRF-Token every write with the cookie must carry
  Role role = Role::kViewer;
  absl::Time expires;
};

// The dashboard API's authentication: the same tokens and roles as the gRPC services (through
// the gateway's Authorizer), either as an `Authorization: Bearer` header (scripts) or through a
// session that a sign-in with a token opens (the pages). A session lives in an HTTP-only,
// SameSite=Strict cookie that scripts cannot read and other sites cannot send; its writes must
// also carry the session's CSRF token in a header, which only our own pages are given.
class HttpAuth {
 public:
  static constexpr char kCookieName[] = "sf_session";
  static constexpr char kCsrfHeader[] = "X-CSRF-Token";

  explicit HttpAuth(const Authorizer* auth, absl::Duration session_lifetime = absl::Hours(12))
      : auth_(auth), session_lifetime_(session_lifetime) {}

  // The caller's role if it may make a call needing `needed`: UNAUTHENTICATED without a valid
  // token or session, PERMISSION_DENIED for a role that may not, or for a write (any method but
  // GET and HEAD) by a session without its CSRF token.
  absl::StatusOr<Role> Check(const httplib::Request& request, Role needed);

  // A new session for `token`; UNAUTHENTICATED for a token the gateway does not accept.
  absl::StatusOr<Session> SignIn(absl::string_view token);
  // The live session of the request's cookie, if any.
  std::optional<Session> SessionOf(const httplib::Request& request);
  void SignOut(const httplib::Request& request);

  // The Set-Cookie values that open and end a session.
  static std::string SessionCookie(const Session& session);
  static std::string ClearedCookie();

 private:
  const Authorizer* auth_;
  const absl::Duration session_lifetime_;
  absl::Mutex mu_;
  absl::flat_hash_map<std::string, Session> sessions_ ABSL_GUARDED_BY(mu_);
};

std::string RoleName(Role role);

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_HTTP_AUTH_H_
