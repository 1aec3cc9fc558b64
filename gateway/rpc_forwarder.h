#ifndef SCANFORGE_GATEWAY_RPC_FORWARDER_H_
#define SCANFORGE_GATEWAY_RPC_FORWARDER_H_

#include <grpcpp/channel.h>
#include <grpcpp/generic/async_generic_service.h>

#include <memory>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/synchronization/mutex.h"
#include "common/jobs/service_registry.h"
#include "common/rpc/auth.h"
#include "gateway/worker_roster.h"

namespace scanforge {

// An interactive gRPC service that the gateway does not host: its calls go to a worker that runs
// one of `kinds` and announced where it answers them.
struct ForwardedRpcService {
  std::string name;  // full gRPC name: "scanforge.v1.CollisionService"
  std::vector<std::string> kinds;
};

// The interactive services of `services` (those with an rpc_service), to forward.
std::vector<ForwardedRpcService> ForwardedRpcServicesOf(
    const std::vector<const ServiceDefinition*>& services);

// Receives every call to a method no registered service has. A call to a forwarded service is
// checked here (a token of any role: the viewer role may call interactive services) and relayed
// to one of the workers announcing an address for it, in turn (ForwardedCall); UNAVAILABLE
// naming the service and the flag when none does, UNIMPLEMENTED for any other method.
class RpcForwarder final : public grpc::CallbackGenericService {
 public:
  RpcForwarder(std::vector<ForwardedRpcService> services, WorkerRoster* roster,
               const Authorizer* auth)
      : services_(std::move(services)), roster_(roster), auth_(auth) {}

  grpc::ServerGenericBidiReactor* CreateReactor(
      grpc::GenericCallbackServerContext* context) override;

 private:
  // The channel to the worker at `address`, made once and kept: gRPC reconnects by itself.
  std::shared_ptr<grpc::Channel> ChannelTo(const std::string& address);

  const std::vector<ForwardedRpcService> services_;
  WorkerRoster* const roster_;
  const Authorizer* const auth_;
  absl::Mutex mu_;
  absl::flat_hash_map<std::string, std::shared_ptr<grpc::Channel>> channels_ ABSL_GUARDED_BY(mu_);
  size_t next_ ABSL_GUARDED_BY(mu_) = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_RPC_FORWARDER_H_
