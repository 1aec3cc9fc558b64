#include "worker/worker_main.h"

#include <unistd.h>

#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/cli/flag_set.h"
#include "common/rpc/client_flags.h"
#include "common/rpc/health_server.h"
#include "common/store/remote_store.h"
#include "common/util/signals.h"
#include "spdlog/spdlog.h"
#include "worker/grpc_job_broker.h"
#include "worker/rpc_server.h"
#include "worker/worker.h"

namespace scanforge {

int RunWorkerMain(int argc, char** argv, const ServiceRegistry& registry) {
  BlockTerminationSignals();
  ConnectionFlags connection;
  std::vector<std::string> services;
  int32_t concurrency = 1;
  std::string worker_id;
  std::string health_listen;
  std::string rpc_listen;
  std::string rpc_address;
  int64_t heartbeat_ms = 1000;
  int64_t lease_wait_ms = 5000;
  int64_t shutdown_grace_ms = 30'000;
  cli::FlagSet flags(
      {.name = "scanforge-worker",
       .summary = "runs scanforge jobs leased from a gateway.",
       .usage = "--gateway=HOST:PORT --token_file=FILE [--services=a,b] [--concurrency=N]",
       .details = absl::StrCat("Services: ", absl::StrJoin(registry.service_names(), ", "), "."),
       .example = "scanforge-worker --gateway=gateway:50051 --token_file=/run/secrets/worker"});
  flags.Add("services", &services, "Services to host (default: all of them).");
  flags.Add("concurrency", &concurrency, "Jobs run at once.");
  flags.Add("worker_id", &worker_id, "Name in leases and logs (default: host:pid).");
  flags.Add("health_listen", &health_listen,
            "Serve grpc.health.v1 and reflection on this address (e.g. 0.0.0.0:50052).");
  flags.Add("rpc_listen", &rpc_listen,
            "Answer the hosted services' interactive calls (e.g. CollisionService), forwarded by "
            "the gateway, on this address (e.g. 0.0.0.0:50053; reachable from the gateway only: "
            "the gateway checks the tokens).");
  flags.Add("rpc_address", &rpc_address,
            "The address the gateway reaches --rpc_listen at (default: --rpc_listen with its "
            "port, a wildcard host replaced by this host's name).");
  flags.Add("heartbeat_ms", &heartbeat_ms, "Interval between heartbeats of a running job.");
  flags.Add("lease_wait_ms", &lease_wait_ms, "Long-poll wait of each lease call.");
  flags.Add("shutdown_grace_ms", &shutdown_grace_ms,
            "On SIGTERM, time running jobs get to finish before their leases are released.");
  AddConnectionFlags(flags, &connection);
  const cli::ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();

  absl::StatusOr<std::vector<std::string>> kinds = registry.KindsOf(services);
  if (!kinds.ok()) {
    spdlog::critical("{}", kinds.status().ToString());
    return 2;
  }
  if (concurrency < 1) {
    spdlog::critical("--concurrency: at least 1");
    return 2;
  }
  absl::StatusOr<ChannelOptions> channel_options = ChannelOptionsFrom(connection);
  if (!channel_options.ok()) {
    spdlog::critical("{}", channel_options.status().ToString());
    return 2;
  }
  absl::StatusOr<GatewayChannel> broker_channel = GatewayChannel::Open(*channel_options);
  absl::StatusOr<GatewayChannel> store_channel = GatewayChannel::Open(*channel_options);
  if (!broker_channel.ok() || !store_channel.ok()) {
    spdlog::critical("cannot connect to {}", channel_options->target);
    return 2;
  }

  std::unique_ptr<grpc::Server> health;
  if (!health_listen.empty()) {
    absl::StatusOr<std::unique_ptr<grpc::Server>> server = StartHealthServer(health_listen);
    if (!server.ok()) {
      spdlog::critical("{}", server.status().ToString());
      return 2;
    }
    health = *std::move(server);
  }

  WorkerOptions options;
  options.worker_id = worker_id;
  if (options.worker_id.empty()) {
    char host[256] = {};
    gethostname(host, sizeof(host) - 1);
    options.worker_id = absl::StrCat(host, ":", getpid());
  }
  options.kinds = *kinds;
  options.concurrency = concurrency;
  options.heartbeat_interval = absl::Milliseconds(heartbeat_ms);
  options.lease_wait = absl::Milliseconds(lease_wait_ms);

  RemoteStore store(*std::move(store_channel));
  std::optional<WorkerRpcServer> rpc;
  if (!rpc_listen.empty()) {
    absl::StatusOr<WorkerRpcServer> server =
        StartWorkerRpcServer(rpc_listen, rpc_address, registry.Hosted(services), &store);
    if (!server.ok()) {
      spdlog::critical("{}", server.status().ToString());
      return 2;
    }
    rpc = *std::move(server);
    spdlog::info("interactive calls answered on {}", rpc->address);
  }
  GrpcJobBroker broker(*std::move(broker_channel), rpc.has_value() ? rpc->address : "");
  Worker worker(options, &registry, &broker, &store);
  worker.Start();
  spdlog::info("worker {} serving {} with {} slot(s) from {}", options.worker_id,
               absl::StrJoin(*kinds, ","), options.concurrency, channel_options->target);

  WaitForTerminationSignal();
  spdlog::info("worker {}: stopping (grace {} ms)", options.worker_id, shutdown_grace_ms);
  worker.Stop(absl::Milliseconds(shutdown_grace_ms));
  // Calls in flight get the same grace as jobs, then are cancelled.
  if (rpc.has_value()) {
    rpc->server->Shutdown(absl::ToChronoTime(absl::Now() + absl::Milliseconds(shutdown_grace_ms)));
  }
  if (health != nullptr) health->Shutdown();
  return 0;
}

}  // namespace scanforge
