#include "common/rpc/client_flags.h"

#include <cstdlib>

#include "absl/flags/flag.h"
#include "absl/strings/ascii.h"
#include "common/util/file.h"

ABSL_FLAG(std::string, gateway, "localhost:50051", "Address of the scanforge gateway.");
ABSL_FLAG(std::string, token, "", "Bearer token (default: $SCANFORGE_TOKEN).");
ABSL_FLAG(std::string, token_file, "", "File holding the bearer token.");
ABSL_FLAG(std::string, tls_ca, "", "PEM CA certificate; set to connect over TLS.");

namespace scanforge {

absl::StatusOr<ChannelOptions> ChannelOptionsFromFlags() {
  ChannelOptions options;
  options.target = absl::GetFlag(FLAGS_gateway);
  options.tls_ca_file = absl::GetFlag(FLAGS_tls_ca);
  options.token = absl::GetFlag(FLAGS_token);
  if (const std::string file = absl::GetFlag(FLAGS_token_file); !file.empty()) {
    absl::StatusOr<std::string> token = ReadFileToString(file, "token");
    if (!token.ok()) return token.status();
    options.token = std::string(absl::StripAsciiWhitespace(*token));
  }
  if (options.token.empty()) {
    if (const char* env = std::getenv("SCANFORGE_TOKEN"); env != nullptr) options.token = env;
  }
  return options;
}

}  // namespace scanforge
