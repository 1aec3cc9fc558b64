#ifndef SCANFORGE_COMMON_RPC_STATUS_H_
#define SCANFORGE_COMMON_RPC_STATUS_H_

#include <grpcpp/support/status.h>

#include "absl/status/status.h"

namespace scanforge {

// absl::Status is used everywhere inside; gRPC status only at the edge. The codes are the same
// numbers, so the mapping keeps code and message.
grpc::Status ToGrpcStatus(const absl::Status& status);
absl::Status FromGrpcStatus(const grpc::Status& status);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RPC_STATUS_H_
