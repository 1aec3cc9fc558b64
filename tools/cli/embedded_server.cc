#include "tools/cli/embedded_server.h"

#include <unistd.h>

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "services/all_services.h"
#include "services/ground/adapter/ground_floor_source.h"
#include "spdlog/spdlog.h"

namespace scanforge::cli {

absl::StatusOr<std::unique_ptr<EmbeddedServer>> EmbeddedServer::Start(
    EmbeddedServerOptions options) {
  std::unique_ptr<EmbeddedServer> server(new EmbeddedServer());
  const ServiceRegistry& registry = AllServices();
  absl::StatusOr<std::vector<std::string>> kinds = registry.KindsOf(options.services);
  if (!kinds.ok()) return kinds.status();
  server->kinds_ = *std::move(kinds);
  server->workers_ = options.workers;
  GatewayOptions& gateway = options.gateway;
  gateway.queue.known_kinds = registry.kinds();
  gateway.floor_source = GroundFloorSource();
  // The in-process workers' services answer their interactive calls on this port; those of the
  // other services are forwarded to external workers.
  std::vector<const ServiceDefinition*> external;
  const std::vector<const ServiceDefinition*> hosted = registry.Hosted(options.services);
  for (const ServiceDefinition& service : registry.services()) {
    const bool in_process =
        options.workers > 0 && std::find(hosted.begin(), hosted.end(), &service) != hosted.end();
    if (!service.rpc_service) continue;
    if (in_process) {
      gateway.rpc_services.push_back(service.rpc_service);
    } else {
      external.push_back(&service);
    }
  }
  gateway.forwarded_rpc_services = ForwardedRpcServicesOf(external);
  if (gateway.tokens_file.empty() && !gateway.insecure_no_auth) {
    absl::StatusOr<ServeTokens> tokens = EnsureServeTokens(gateway.data_dir);
    if (!tokens.ok()) return tokens.status();
    server->tokens_ = *std::move(tokens);
    gateway.tokens_file = server->tokens_.tokens_file;
    spdlog::info(
        "{} tokens in {}{}", server->tokens_.created ? "created" : "using",
        server->tokens_.tokens_file,
        server->tokens_.operator_token_file.empty()
            ? ""
            : absl::StrCat("; clients use --token_file=", server->tokens_.operator_token_file));
  } else {
    server->tokens_.tokens_file = gateway.tokens_file;
  }
  absl::StatusOr<std::unique_ptr<Gateway>> started = Gateway::Start(gateway);
  if (!started.ok()) return started.status();
  server->gateway_ = *std::move(started);

  server->broker_ = std::make_unique<LocalJobBroker>(server->gateway_->queue());
  if (options.workers > 0) {
    WorkerOptions worker_options;
    worker_options.worker_id = absl::StrCat("serve:", getpid());
    worker_options.kinds = server->kinds_;
    worker_options.concurrency = options.workers;
    // A local lease poll costs nothing, and Stop waits for the one in flight: keep it short.
    worker_options.lease_wait = absl::Seconds(1);
    server->worker_.emplace(worker_options, &registry, server->broker_.get(),
                            server->gateway_->store());
    server->worker_->Start();
  }
  return server;
}

void EmbeddedServer::Stop(absl::Duration grace) {
  if (stopped_) return;
  stopped_ = true;
  if (worker_.has_value()) worker_->Stop(grace);
  gateway_->Shutdown();
}

EmbeddedServer::~EmbeddedServer() {
  // The worker goes first: it uses the gateway's queue and store.
  worker_.reset();
  gateway_.reset();
}

}  // namespace scanforge::cli
