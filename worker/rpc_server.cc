#include "worker/rpc_server.h"

#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server_builder.h>
#include <unistd.h>

#include "absl/strings/str_cat.h"
#include "common/rpc/channel.h"

namespace scanforge {
namespace {

// `listen` with the bound port, and this host's name for a wildcard host, which the gateway
// could not dial.
std::string AnnouncedAddress(const std::string& listen, int port) {
  const size_t colon = listen.rfind(':');
  std::string host = colon == std::string::npos ? listen : listen.substr(0, colon);
  if (host.empty() || host == "0.0.0.0" || host == "[::]") {
    char name[256] = {};
    gethostname(name, sizeof(name) - 1);
    host = name;
  }
  return absl::StrCat(host, ":", port);
}

}  // namespace

absl::StatusOr<WorkerRpcServer> StartWorkerRpcServer(
    const std::string& listen, const std::string& announce,
    const std::vector<const ServiceDefinition*>& hosted, Store* store) {
  WorkerRpcServer result;
  for (const ServiceDefinition* service : hosted) {
    if (service->rpc_service) result.services.push_back(service->rpc_service(store, nullptr));
  }
  if (result.services.empty()) {
    return absl::InvalidArgumentError(
        "--rpc_listen: none of the hosted services answers interactive calls");
  }
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(listen, grpc::InsecureServerCredentials(), &port);
  builder.SetMaxReceiveMessageSize(kMaxMessageBytes);
  builder.SetMaxSendMessageSize(kMaxMessageBytes);
  for (const auto& service : result.services) builder.RegisterService(service.get());
  result.server = builder.BuildAndStart();
  if (result.server == nullptr || port == 0) {
    return absl::UnavailableError(absl::StrCat("--rpc_listen: cannot listen on ", listen));
  }
  result.address = announce.empty() ? AnnouncedAddress(listen, port) : announce;
  return result;
}

}  // namespace scanforge
