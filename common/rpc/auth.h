#ifndef SCANFORGE_COMMON_RPC_AUTH_H_
#define SCANFORGE_COMMON_RPC_AUTH_H_

#include <grpcpp/server_context.h>

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// What a bearer token may do. Operators may do all a viewer may; workers may read like a viewer
// and use the internal WorkerService and StoreService.
enum class Role { kViewer, kOperator, kWorker };

absl::StatusOr<Role> ParseRole(absl::string_view name);

// Whether a token of role `have` may make a call that needs `needed`: operators can do what
// viewers can; workers can read like viewers.
bool Allows(Role have, Role needed);

// The tokens a gateway accepts. Tokens are kept only as SHA-256 digests and every lookup compares
// against all of them in constant time, so neither timing nor memory reveals a token.
class TokenTable {
 public:
  // A file of lines `<role> <token>`; blank lines and lines starting with '#' are ignored.
  static absl::StatusOr<TokenTable> LoadFile(const std::string& path);
  static absl::StatusOr<TokenTable> Parse(absl::string_view text, absl::string_view source);

  // The role of `token`, or NOT_FOUND.
  absl::StatusOr<Role> Lookup(absl::string_view token) const;
  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::string digest;  // raw 32-byte SHA-256 of the token
    Role role;
  };
  std::vector<Entry> entries_;
};

// Checks the `authorization: Bearer <token>` metadata of a call. With no table, every call is
// allowed (the explicit --insecure-no-auth mode).
class Authorizer {
 public:
  explicit Authorizer(const TokenTable* tokens) : tokens_(tokens) {}

  // UNAUTHENTICATED for a missing or unknown token, PERMISSION_DENIED for a role that may not
  // make the call.
  // Any server context: the sync services' and the callback API's (the gateway's forwarder).
  absl::Status Check(const grpc::ServerContextBase* context, Role needed) const;
  // The same check of an `authorization` value ("Bearer <token>"), for the dashboard's HTTP
  // API; returns the token's role (`needed` when every call is allowed).
  absl::StatusOr<Role> CheckAuthorization(absl::string_view value, Role needed) const;
  // The same check of a bare token (a dashboard session signed in with it).
  absl::StatusOr<Role> CheckToken(absl::string_view token, Role needed) const;
  // Whether calls are checked at all (not --insecure_no_auth).
  bool enabled() const { return tokens_ != nullptr; }

 private:
  const TokenTable* tokens_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RPC_AUTH_H_
