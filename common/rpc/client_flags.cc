#include "common/rpc/client_flags.h"

#include <cstdlib>

#include "absl/strings/ascii.h"
#include "common/util/file.h"

namespace scanforge {

void AddConnectionFlags(cli::FlagSet& flags, ConnectionFlags* connection) {
  flags.Group("Connection");
  flags.Add("gateway", &connection->gateway, "Address of the scanforge gateway.");
  flags.Add("token", &connection->token, "Bearer token (default: $SCANFORGE_TOKEN).");
  flags.Add("token_file", &connection->token_file, "File holding the bearer token.");
  flags.Add("tls_ca", &connection->tls_ca, "PEM CA certificate; set to connect over TLS.");
}

absl::StatusOr<ChannelOptions> ChannelOptionsFrom(const ConnectionFlags& connection) {
  ChannelOptions options;
  options.target = connection.gateway;
  options.tls_ca_file = connection.tls_ca;
  options.token = connection.token;
  if (!connection.token_file.empty()) {
    absl::StatusOr<std::string> token = ReadFileToString(connection.token_file, "token");
    if (!token.ok()) return token.status();
    options.token = std::string(absl::StripAsciiWhitespace(*token));
  }
  if (options.token.empty()) {
    if (const char* env = std::getenv("SCANFORGE_TOKEN"); env != nullptr) options.token = env;
  }
  return options;
}

}  // namespace scanforge
