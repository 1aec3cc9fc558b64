#ifndef SCANFORGE_WORKER_RPC_SERVER_H_
#define SCANFORGE_WORKER_RPC_SERVER_H_

#include <grpcpp/impl/service_type.h>
#include <grpcpp/server.h>

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/jobs/service_registry.h"
#include "common/store/store.h"

namespace scanforge {

// A worker's server for the interactive calls of the services it hosts (their rpc_service), for
// the gateway to forward calls to.
struct WorkerRpcServer {
  std::unique_ptr<grpc::Server> server;
  std::vector<std::unique_ptr<grpc::Service>> services;
  // What the worker announces to the gateway (LeaseRequest.rpc_address).
  std::string address;
};

// Serves on `listen` (port 0 picks one) the rpc_service of each of `hosted` that has one, on
// `store`. The services check no token: the gateway checked the caller's before it forwarded the
// call, so `listen` must be reachable only from the gateway. `announce` is the address the
// gateway reaches the server at; empty: `listen` with the port bound, a wildcard host replaced
// by this host's name.
absl::StatusOr<WorkerRpcServer> StartWorkerRpcServer(
    const std::string& listen, const std::string& announce,
    const std::vector<const ServiceDefinition*>& hosted, Store* store);

}  // namespace scanforge

#endif  // SCANFORGE_WORKER_RPC_SERVER_H_
