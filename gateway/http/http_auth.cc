#include "gateway/http/http_auth.h"

#include <openssl/crypto.h>

#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "common/util/ids.h"

namespace scanforge::http {
namespace {

// The value of cookie `name` in the request's Cookie headers; empty if absent.
std::string CookieValue(const httplib::Request& request, absl::string_view name) {
  const size_t count = request.get_header_value_count("Cookie");
  for (size_t i = 0; i < count; ++i) {
    const std::string header = request.get_header_value("Cookie", i);
    for (absl::string_view part : absl::StrSplit(header, ';')) {
      part = absl::StripAsciiWhitespace(part);
      if (absl::ConsumePrefix(&part, name) && absl::ConsumePrefix(&part, "=")) {
        return std::string(part);
      }
    }
  }
  return "";
}

bool SameSecret(absl::string_view a, absl::string_view b) {
  return a.size() == b.size() && CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

bool IsWrite(const httplib::Request& request) {
  return request.method != "GET" && request.method != "HEAD";
}

}  // namespace

std::string RoleName(Role role) {
  switch (role) {
    case Role::kViewer:
      return "viewer";
    case Role::kOperator:
      return "operator";
    case Role::kWorker:
      return "worker";
  }
  return "viewer";
}

absl::StatusOr<Role> HttpAuth::Check(const httplib::Request& request, Role needed) {
  if (request.has_header("Authorization")) {
    return auth_->CheckAuthorization(request.get_header_value("Authorization"), needed);
  }
  std::optional<Session> session = SessionOf(request);
  if (!session.has_value()) {
    if (!auth_->enabled()) return needed;
    return absl::UnauthenticatedError("sign in, or send 'Authorization: Bearer <token>'");
  }
  if (!Allows(session->role, needed)) {
    return absl::PermissionDeniedError("the token's role may not make this call");
  }
  if (IsWrite(request) && !SameSecret(request.get_header_value(kCsrfHeader), session->csrf)) {
    return absl::PermissionDeniedError(absl::StrCat(
        "a write with the session cookie needs the session's ", kCsrfHeader, " header"));
  }
  return session->role;
}

absl::StatusOr<Session> HttpAuth::SignIn(absl::string_view token) {
  // Without auth every call is allowed, as an operator's.
  absl::StatusOr<Role> role =
      auth_->enabled() ? auth_->CheckToken(token, Role::kViewer) : Role::kOperator;
  if (!role.ok()) return role.status();
  absl::StatusOr<std::string> id = RandomSecretHex();
  if (!id.ok()) return id.status();
  absl::StatusOr<std::string> csrf = RandomSecretHex();
  if (!csrf.ok()) return csrf.status();
  Session session{*id, *csrf, *role, absl::Now() + session_lifetime_};
  absl::MutexLock lock(&mu_);
  // Sign-ins are rare: dropping expired sessions here keeps the table small.
  const absl::Time now = absl::Now();
  absl::erase_if(sessions_, [now](const auto& entry) { return entry.second.expires < now; });
  sessions_[session.id] = session;
  return session;
}

std::optional<Session> HttpAuth::SessionOf(const httplib::Request& request) {
  const std::string id = CookieValue(request, kCookieName);
  if (id.empty()) return std::nullopt;
  absl::MutexLock lock(&mu_);
  auto it = sessions_.find(id);
  if (it == sessions_.end() || it->second.expires < absl::Now()) return std::nullopt;
  return it->second;
}

void HttpAuth::SignOut(const httplib::Request& request) {
  const std::string id = CookieValue(request, kCookieName);
  absl::MutexLock lock(&mu_);
  sessions_.erase(id);
}

std::string HttpAuth::SessionCookie(const Session& session) {
  return absl::StrCat(kCookieName, "=", session.id, "; Path=/; HttpOnly; SameSite=Strict");
}

std::string HttpAuth::ClearedCookie() {
  return absl::StrCat(kCookieName, "=; Path=/; HttpOnly; SameSite=Strict; Max-Age=0");
}

}  // namespace scanforge::http
