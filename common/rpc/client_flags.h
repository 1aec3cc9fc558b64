#ifndef SCANFORGE_COMMON_RPC_CLIENT_FLAGS_H_
#define SCANFORGE_COMMON_RPC_CLIENT_FLAGS_H_

#include <string>

#include "absl/status/statusor.h"
#include "common/cli/flag_set.h"
#include "common/rpc/channel.h"

namespace scanforge {

// How a client reaches the gateway, as given on its command line.
struct ConnectionFlags {
  std::string gateway = "localhost:50051";
  std::string token;       // default: $SCANFORGE_TOKEN
  std::string token_file;  // a file holding the token (takes precedence over --token)
  std::string tls_ca;      // PEM CA certificate; set to connect over TLS
};

// --gateway, --token, --token_file, --tls_ca under a "Connection" group, for the CLI and the
// worker.
void AddConnectionFlags(cli::FlagSet& flags, ConnectionFlags* connection);

// The channel options: the token read from --token_file, or --token, or $SCANFORGE_TOKEN.
absl::StatusOr<ChannelOptions> ChannelOptionsFrom(const ConnectionFlags& connection);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RPC_CLIENT_FLAGS_H_
