#include "common/rpc/auth.h"

#include <openssl/crypto.h>
#include <openssl/sha.h>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/util/file.h"

namespace scanforge {
namespace {

std::string Digest(absl::string_view token) {
  std::string digest(SHA256_DIGEST_LENGTH, '\0');
  SHA256(reinterpret_cast<const unsigned char*>(token.data()), token.size(),
         reinterpret_cast<unsigned char*>(digest.data()));
  return digest;
}

}  // namespace

bool Allows(Role have, Role needed) {
  if (have == needed) return true;
  return needed == Role::kViewer;
}

absl::StatusOr<Role> ParseRole(absl::string_view name) {
  if (name == "viewer") return Role::kViewer;
  if (name == "operator") return Role::kOperator;
  if (name == "worker") return Role::kWorker;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown role '", name, "' (expected viewer, operator or worker)"));
}

absl::StatusOr<TokenTable> TokenTable::LoadFile(const std::string& path) {
  absl::StatusOr<std::string> text = ReadFileToString(path, "token");
  if (!text.ok()) return text.status();
  return Parse(*text, path);
}

absl::StatusOr<TokenTable> TokenTable::Parse(absl::string_view text, absl::string_view source) {
  TokenTable table;
  int line_number = 0;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    ++line_number;
    line = absl::StripAsciiWhitespace(line);
    if (line.empty() || absl::StartsWith(line, "#")) continue;
    std::vector<absl::string_view> fields =
        absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    if (fields.size() != 2) {
      return absl::InvalidArgumentError(
          absl::StrCat(source, ":", line_number, ": expected '<role> <token>'"));
    }
    absl::StatusOr<Role> role = ParseRole(fields[0]);
    if (!role.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(source, ":", line_number, ": ", role.status().message()));
    }
    if (fields[1].size() < 16) {
      return absl::InvalidArgumentError(
          absl::StrCat(source, ":", line_number, ": token shorter than 16 characters"));
    }
    table.entries_.push_back({Digest(fields[1]), *role});
  }
  if (table.entries_.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": no tokens"));
  }
  return table;
}

absl::StatusOr<Role> TokenTable::Lookup(absl::string_view token) const {
  const std::string digest = Digest(token);
  // Visit every entry whatever matches, so the time taken does not say which one did.
  int found = -1;
  for (size_t i = 0; i < entries_.size(); ++i) {
    const bool same = CRYPTO_memcmp(digest.data(), entries_[i].digest.data(), digest.size()) == 0;
    found = same ? static_cast<int>(i) : found;
  }
  if (found < 0) return absl::NotFoundError("unknown token");
  return entries_[found].role;
}

absl::Status Authorizer::Check(const grpc::ServerContextBase* context, Role needed) const {
  if (tokens_ == nullptr) return absl::OkStatus();
  const auto& metadata = context->client_metadata();
  auto it = metadata.find("authorization");
  if (it == metadata.end()) {
    return absl::UnauthenticatedError("missing 'authorization: Bearer <token>' metadata");
  }
  return CheckAuthorization(absl::string_view(it->second.data(), it->second.size()), needed)
      .status();
}

absl::StatusOr<Role> Authorizer::CheckAuthorization(absl::string_view value, Role needed) const {
  if (tokens_ == nullptr) return needed;
  constexpr absl::string_view kBearer = "Bearer ";
  if (!absl::StartsWith(value, kBearer)) {
    return absl::UnauthenticatedError("authorization metadata is not a Bearer token");
  }
  return CheckToken(value.substr(kBearer.size()), needed);
}

absl::StatusOr<Role> Authorizer::CheckToken(absl::string_view token, Role needed) const {
  if (tokens_ == nullptr) return needed;
  absl::StatusOr<Role> role = tokens_->Lookup(token);
  if (!role.ok()) return absl::UnauthenticatedError("unknown bearer token");
  if (!Allows(*role, needed)) {
    return absl::PermissionDeniedError("the token's role may not make this call");
  }
  return role;
}

}  // namespace scanforge
