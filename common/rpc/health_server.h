#ifndef SCANFORGE_COMMON_RPC_HEALTH_SERVER_H_
#define SCANFORGE_COMMON_RPC_HEALTH_SERVER_H_

#include <grpcpp/server.h>

#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace scanforge {

// A server with only grpc.health.v1 and reflection, for processes that serve no API of their
// own (workers), so probes reach them like the gateway.
absl::StatusOr<std::unique_ptr<grpc::Server>> StartHealthServer(const std::string& listen);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RPC_HEALTH_SERVER_H_
