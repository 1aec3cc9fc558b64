#ifndef SCANFORGE_TOOLS_CLI_SERVE_TOKENS_H_
#define SCANFORGE_TOOLS_CLI_SERVE_TOKENS_H_

#include <string>

#include "absl/status/statusor.h"

namespace scanforge::cli {

struct ServeTokens {
  std::string tokens_file;          // `<role> <token>` lines, for the gateway
  std::string operator_token_file;  // the operator token alone, for --token_file; may be empty
  bool created = false;             // made by this call
};

// `scanforge serve` is secure by default: without a --tokens_file it uses `<data_dir>/tokens`,
// created on first run with one random token per role (operator, viewer, worker), beside
// `<data_dir>/operator.token`. Both files are readable by their owner only.
absl::StatusOr<ServeTokens> EnsureServeTokens(const std::string& data_dir);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_SERVE_TOKENS_H_
