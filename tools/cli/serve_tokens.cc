#include "tools/cli/serve_tokens.h"

#include <filesystem>
#include <fstream>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/util/atomic_file.h"
#include "common/util/ids.h"

namespace scanforge::cli {

absl::StatusOr<ServeTokens> EnsureServeTokens(const std::string& data_dir) {
  ServeTokens tokens;
  tokens.tokens_file = data_dir + "/tokens";
  tokens.operator_token_file = data_dir + "/operator.token";
  std::error_code error;
  if (std::filesystem::exists(tokens.tokens_file, error)) {
    // A tokens file written by hand may come without one.
    if (!std::filesystem::exists(tokens.operator_token_file, error)) {
      tokens.operator_token_file.clear();
    }
    return tokens;
  }
  std::filesystem::create_directories(data_dir, error);
  if (error) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot create data directory ", data_dir, ": ", error.message()));
  }

  std::string table = "# Bearer tokens of this scanforge server: <role> <token>.\n";
  std::string operator_token;
  for (const char* role : {"operator", "viewer", "worker"}) {
    absl::StatusOr<std::string> token = RandomSecretHex();
    if (!token.ok()) return token.status();
    absl::StrAppend(&table, role, " ", *token, "\n");
    if (absl::string_view(role) == "operator") operator_token = *token;
  }
  // The tokens file goes last: its existence is what marks the set as complete.
  if (absl::Status s = WriteFileAtomically(tokens.operator_token_file, operator_token + "\n", 0600);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = WriteFileAtomically(tokens.tokens_file, table, 0600); !s.ok()) return s;
  tokens.created = true;
  return tokens;
}

}  // namespace scanforge::cli
