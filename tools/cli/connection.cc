#include "tools/cli/connection.h"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "common/rpc/client_flags.h"
#include "common/rpc/status.h"

namespace scanforge::cli {
namespace {

constexpr std::chrono::seconds kUnaryDeadline(30);

}  // namespace

absl::StatusOr<Connection> Connection::FromFlags(const ConnectionFlags& flags) {
  absl::StatusOr<ChannelOptions> options = ChannelOptionsFrom(flags);
  if (!options.ok()) return options.status();
  return Open(*options);
}

absl::StatusOr<Connection> Connection::Open(const ChannelOptions& options) {
  absl::StatusOr<GatewayChannel> channel = GatewayChannel::Open(options);
  if (!channel.ok()) return channel.status();
  return Connection(*std::move(channel), options.target);
}

void Connection::PrepareUnary(grpc::ClientContext* context) const {
  context->set_deadline(std::chrono::system_clock::now() + kUnaryDeadline);
  channel_.Prepare(context);
}

void Connection::PrepareStream(grpc::ClientContext* context) const { channel_.Prepare(context); }

absl::Status Connection::Check(const grpc::Status& status) const {
  const absl::Status result = FromGrpcStatus(status);
  switch (result.code()) {
    case absl::StatusCode::kUnavailable:
      return absl::UnavailableError(
          absl::StrCat("cannot reach the gateway at ", target_,
                       " (is it running? see --gateway): ", result.message()));
    case absl::StatusCode::kDeadlineExceeded:
      return absl::DeadlineExceededError(
          absl::StrCat("the gateway at ", target_, " did not answer in time: ", result.message()));
    case absl::StatusCode::kUnauthenticated:
      return absl::UnauthenticatedError(absl::StrCat(
          result.message(), " (pass the token with --token_file, --token or $SCANFORGE_TOKEN)"));
    default:
      return result;
  }
}

}  // namespace scanforge::cli
