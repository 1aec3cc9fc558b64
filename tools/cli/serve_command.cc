// `scanforge serve`: the embedded default. Gateway, RocksDB store and in-process workers in one
// process, nothing else to install or start.
#include <unistd.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/util/atomic_file.h"
#include "common/util/signals.h"
#include "gateway/gateway.h"
#include "gateway/gateway_flags.h"
#include "gateway/local_job_broker.h"
#include "services/all_services.h"
#include "services/ground/adapter/ground_floor_source.h"
#include "spdlog/spdlog.h"
#include "tools/cli/commands.h"
#include "tools/cli/serve_tokens.h"
#include "worker/worker.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "serve";

// Time running jobs get to finish on SIGTERM before their leases go back to the queue.
constexpr absl::Duration kShutdownGrace = absl::Seconds(30);

}  // namespace

int RunServeCommand(int argc, char** argv) {
  BlockTerminationSignals();
  GatewayOptions options;
  // A standalone gateway serves the network; the embedded server is for this machine unless
  // --listen says otherwise.
  options.listen = "127.0.0.1:50051";
  int32_t workers = 2;
  std::vector<std::string> services;
  std::string port_file;
  FlagSet flags({.name = "scanforge serve",
                 .summary = "runs the gateway, the store and in-process workers in one process.",
                 .usage = "[--data_dir=DIR] [--listen=HOST:PORT] [--workers=N] [--port_file=FILE]",
                 .details =
                     "Without --tokens_file or --insecure_no_auth, the tokens are DIR/tokens, "
                     "created on first run\nwith one random token per role; clients use the "
                     "operator's with\n--token_file=DIR/operator.token.",
                 .example = "scanforge serve --data_dir=scanforge-data"});
  flags.Add("workers", &workers,
            "Jobs run at once by in-process workers; 0: none, jobs wait for external workers.");
  flags.Add("services", &services, "Services the in-process workers host (default: all).");
  flags.Add("port_file", &port_file,
            "Write the port served on to this file once ready (for scripts and tests).");
  AddGatewayFlags(flags, &options);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (!line.args().empty()) return UsageError(kCommand, "takes no arguments");
  if (workers < 0) return UsageError(kCommand, "--workers: 0 or more");

  const ServiceRegistry& registry = AllServices();
  absl::StatusOr<std::vector<std::string>> kinds = registry.KindsOf(services);
  if (!kinds.ok()) return UsageError(kCommand, kinds.status().message());
  options.queue.known_kinds = registry.kinds();
  options.floor_source = GroundFloorSource();
  // The in-process workers' services answer their interactive calls on this port; those of the
  // other services are forwarded to external workers.
  std::vector<const ServiceDefinition*> external;
  const std::vector<const ServiceDefinition*> hosted = registry.Hosted(services);
  for (const ServiceDefinition& service : registry.services()) {
    const bool in_process =
        workers > 0 && std::find(hosted.begin(), hosted.end(), &service) != hosted.end();
    if (!service.rpc_service) continue;
    if (in_process) {
      options.rpc_services.push_back(service.rpc_service);
    } else {
      external.push_back(&service);
    }
  }
  options.forwarded_rpc_services = ForwardedRpcServicesOf(external);
  if (options.tokens_file.empty() && !options.insecure_no_auth) {
    absl::StatusOr<ServeTokens> tokens = EnsureServeTokens(options.data_dir);
    if (!tokens.ok()) return Fail(kCommand, tokens.status());
    options.tokens_file = tokens->tokens_file;
    spdlog::info("{} tokens in {}{}", tokens->created ? "created" : "using", tokens->tokens_file,
                 tokens->operator_token_file.empty()
                     ? ""
                     : absl::StrCat("; clients use --token_file=", tokens->operator_token_file));
  }
  absl::StatusOr<std::unique_ptr<Gateway>> gateway = Gateway::Start(options);
  if (!gateway.ok()) return Fail(kCommand, gateway.status());

  LocalJobBroker broker((*gateway)->queue());
  std::optional<Worker> worker;
  if (workers > 0) {
    WorkerOptions worker_options;
    worker_options.worker_id = absl::StrCat("serve:", getpid());
    worker_options.kinds = *kinds;
    worker_options.concurrency = workers;
    // A local lease poll costs nothing, and Stop waits for the one in flight: keep it short.
    worker_options.lease_wait = absl::Seconds(1);
    worker.emplace(worker_options, &registry, &broker, (*gateway)->store());
    worker->Start();
  }
  // Written once the workers run too, so a script that sees the port finds the server ready.
  if (!port_file.empty()) {
    if (absl::Status s =
            WriteFileAtomically(port_file, absl::StrCat((*gateway)->port(), "\n"), 0644);
        !s.ok()) {
      return Fail(kCommand, s);  // the destructors stop the worker, then the gateway
    }
  }
  spdlog::info(
      "scanforge serve: ready on port {}; {}; stop with Ctrl-C or SIGTERM", (*gateway)->port(),
      workers > 0
          ? absl::StrCat(workers, " in-process job slot(s) for ", absl::StrJoin(*kinds, ","))
          : std::string("no in-process workers"));

  const int signal_number = WaitForTerminationSignal();
  spdlog::info("scanforge serve: signal {}, stopping (running jobs get {}s)", signal_number,
               absl::ToInt64Seconds(kShutdownGrace));
  if (worker.has_value()) worker->Stop(kShutdownGrace);
  (*gateway)->Shutdown();
  return 0;
}

}  // namespace scanforge::cli
