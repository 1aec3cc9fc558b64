#ifndef SCANFORGE_COMMON_RPC_CLIENT_FLAGS_H_
#define SCANFORGE_COMMON_RPC_CLIENT_FLAGS_H_

#include "absl/status/statusor.h"
#include "common/rpc/channel.h"

namespace scanforge {

// The connection flags shared by the CLI and the worker: --gateway, --token, --token_file,
// --tls_ca. The token may also come from $SCANFORGE_TOKEN.
absl::StatusOr<ChannelOptions> ChannelOptionsFromFlags();

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RPC_CLIENT_FLAGS_H_
