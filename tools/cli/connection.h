#ifndef SCANFORGE_TOOLS_CLI_CONNECTION_H_
#define SCANFORGE_TOOLS_CLI_CONNECTION_H_

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>
#include <grpcpp/support/status.h>

#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/rpc/channel.h"
#include "common/rpc/client_flags.h"

namespace scanforge::cli {

// The gateway a command talks to, and the one place that words failed calls so that a person
// can act on them.
class Connection {
 public:
  // The gateway and token named by --gateway, --token, --token_file, --tls_ca, $SCANFORGE_TOKEN.
  static absl::StatusOr<Connection> FromFlags(const ConnectionFlags& flags);
  static absl::StatusOr<Connection> Open(const ChannelOptions& options);

  const std::shared_ptr<grpc::Channel>& channel() const { return channel_.channel(); }

  // Adds the token. Unary calls also get a deadline, so a gateway that hangs cannot hang the
  // command; streams (uploads, downloads, watches) may take as long as they need.
  void PrepareUnary(grpc::ClientContext* context) const;
  void PrepareStream(grpc::ClientContext* context) const;

  // The status of a finished call, with the gateway's address on connection failures and a hint
  // where a token comes from on authentication failures.
  absl::Status Check(const grpc::Status& status) const;

 private:
  Connection(GatewayChannel channel, std::string target)
      : channel_(std::move(channel)), target_(std::move(target)) {}

  GatewayChannel channel_;
  std::string target_;
};

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_CONNECTION_H_
