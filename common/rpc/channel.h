#ifndef SCANFORGE_COMMON_RPC_CHANNEL_H_
#define SCANFORGE_COMMON_RPC_CHANNEL_H_

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>
#include <grpcpp/security/server_credentials.h>

#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace scanforge {

// Message-size limit on every channel and server: large enough for a tile block or a blob chunk,
// small enough that one call cannot exhaust the gateway's memory.
inline constexpr int kMaxMessageBytes = 64 << 20;

struct ChannelOptions {
  std::string target = "localhost:50051";
  std::string tls_ca_file;  // empty: plaintext
  std::string token;        // bearer token; empty: none
};

// A client connection to a gateway.
class GatewayChannel {
 public:
  static absl::StatusOr<GatewayChannel> Open(const ChannelOptions& options);

  const std::shared_ptr<grpc::Channel>& channel() const { return channel_; }
  // Adds the bearer token to a call.
  void Prepare(grpc::ClientContext* context) const;

 private:
  std::shared_ptr<grpc::Channel> channel_;
  std::string authorization_;
};

// Plaintext without cert/key, TLS with both.
absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeServerCredentials(
    const std::string& cert_file, const std::string& key_file);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RPC_CHANNEL_H_
