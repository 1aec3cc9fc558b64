#include "worker/worker_main.h"

#include <unistd.h>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/rpc/client_flags.h"
#include "common/rpc/health_server.h"
#include "common/store/remote_store.h"
#include "common/util/flags.h"
#include "common/util/signals.h"
#include "spdlog/spdlog.h"
#include "worker/grpc_job_broker.h"
#include "worker/worker.h"

ABSL_FLAG(std::string, services, "", "Comma-separated services to host (default: all).");
ABSL_FLAG(int32_t, concurrency, 1, "Jobs run at once.");
ABSL_FLAG(std::string, worker_id, "", "Name in leases and logs (default: host:pid).");
ABSL_FLAG(std::string, health_listen, "",
          "Serve grpc.health.v1 and reflection on this address (e.g. 0.0.0.0:50052).");
ABSL_FLAG(int64_t, heartbeat_ms, 1000, "Interval between heartbeats of a running job.");
ABSL_FLAG(int64_t, lease_wait_ms, 5000, "Long-poll wait of each lease call.");
ABSL_FLAG(int64_t, shutdown_grace_ms, 30'000,
          "On SIGTERM, time running jobs get to finish before their leases are released.");

namespace scanforge {

int RunWorkerMain(int argc, char** argv, const ServiceRegistry& registry) {
  BlockTerminationSignals();
  ParseFlags(argc, argv,
             absl::StrCat("scanforge-worker: runs scanforge jobs leased from a gateway.\n"
                          "Services: ",
                          absl::StrJoin(registry.services(), ", "),
                          "\nUsage: scanforge-worker --gateway=HOST:PORT --token_file=FILE "
                          "[--services=a,b] [--concurrency=N]"),
             {"worker/worker_main.cc", "rpc/client_flags.cc"});

  std::vector<std::string> services;
  if (const std::string list = absl::GetFlag(FLAGS_services); !list.empty()) {
    services = absl::StrSplit(list, ',', absl::SkipEmpty());
  }
  absl::StatusOr<std::vector<std::string>> kinds = registry.KindsOf(services);
  if (!kinds.ok()) {
    spdlog::critical("{}", kinds.status().ToString());
    return 2;
  }
  if (absl::GetFlag(FLAGS_concurrency) < 1) {
    spdlog::critical("--concurrency: at least 1");
    return 2;
  }
  absl::StatusOr<ChannelOptions> channel_options = ChannelOptionsFromFlags();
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
  if (const std::string listen = absl::GetFlag(FLAGS_health_listen); !listen.empty()) {
    absl::StatusOr<std::unique_ptr<grpc::Server>> server = StartHealthServer(listen);
    if (!server.ok()) {
      spdlog::critical("{}", server.status().ToString());
      return 2;
    }
    health = *std::move(server);
  }

  WorkerOptions options;
  options.worker_id = absl::GetFlag(FLAGS_worker_id);
  if (options.worker_id.empty()) {
    char host[256] = {};
    gethostname(host, sizeof(host) - 1);
    options.worker_id = absl::StrCat(host, ":", getpid());
  }
  options.kinds = *kinds;
  options.concurrency = absl::GetFlag(FLAGS_concurrency);
  options.heartbeat_interval = absl::Milliseconds(absl::GetFlag(FLAGS_heartbeat_ms));
  options.lease_wait = absl::Milliseconds(absl::GetFlag(FLAGS_lease_wait_ms));

  GrpcJobBroker broker(*std::move(broker_channel));
  RemoteStore store(*std::move(store_channel));
  Worker worker(options, &registry, &broker, &store);
  worker.Start();
  spdlog::info("worker {} serving {} with {} slot(s) from {}", options.worker_id,
               absl::StrJoin(*kinds, ","), options.concurrency, channel_options->target);

  WaitForTerminationSignal();
  spdlog::info("worker {}: stopping (grace {} ms)", options.worker_id,
               absl::GetFlag(FLAGS_shutdown_grace_ms));
  worker.Stop(absl::Milliseconds(absl::GetFlag(FLAGS_shutdown_grace_ms)));
  if (health != nullptr) health->Shutdown();
  return 0;
}

}  // namespace scanforge
