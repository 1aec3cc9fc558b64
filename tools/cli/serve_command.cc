// `scanforge serve`: the embedded default. Gateway, RocksDB store and in-process workers in one
// process, nothing else to install or start.
#include <unistd.h>

#include <memory>
#include <optional>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/util/atomic_file.h"
#include "common/util/signals.h"
#include "gateway/gateway.h"
#include "gateway/gateway_flags.h"
#include "gateway/local_job_broker.h"
#include "services/all_services.h"
#include "spdlog/spdlog.h"
#include "tools/cli/command.h"
#include "tools/cli/commands.h"
#include "tools/cli/serve_tokens.h"
#include "worker/worker.h"

ABSL_FLAG(int32_t, workers, 2,
          "Jobs run at once by in-process workers; 0: none, jobs wait for external workers.");
ABSL_FLAG(std::string, serve_services, "",
          "Comma-separated services the in-process workers host (default: all).");
ABSL_FLAG(std::string, port_file, "",
          "Write the port served on to this file once ready (for scripts and tests).");

ABSL_DECLARE_FLAG(std::string, listen);

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "serve";

// Time running jobs get to finish on SIGTERM before their leases go back to the queue.
constexpr absl::Duration kShutdownGrace = absl::Seconds(30);

}  // namespace

int RunServeCommand(int argc, char** argv) {
  BlockTerminationSignals();
  // A standalone gateway serves the network; the embedded server is for this machine unless
  // --listen says otherwise.
  absl::SetFlag(&FLAGS_listen, "127.0.0.1:50051");
  const std::vector<std::string> args = ParseCommandLine(
      argc, argv,
      {.name = kCommand,
       .summary = "runs the gateway, the store and in-process workers in one process.",
       .usage =
           "[--data_dir=DIR] [--listen=HOST:PORT] [--workers=N] [--port_file=FILE]\n\n"
           "Without --tokens_file or --insecure_no_auth, the tokens are DIR/tokens, created on "
           "first run\nwith one random token per role; clients use the operator's with\n"
           "--token_file=DIR/operator.token.",
       .flag_files = {"tools/cli/serve_command.cc", "gateway/gateway_flags.cc"}});
  if (!args.empty()) return UsageError(kCommand, "takes no arguments");
  const int workers = absl::GetFlag(FLAGS_workers);
  if (workers < 0) return UsageError(kCommand, "--workers: 0 or more");

  ServiceRegistry registry;
  if (absl::Status s = RegisterAllServices(registry); !s.ok()) return Fail(kCommand, s);
  std::vector<std::string> services;
  if (const std::string list = absl::GetFlag(FLAGS_serve_services); !list.empty()) {
    services = absl::StrSplit(list, ',', absl::SkipEmpty());
  }
  absl::StatusOr<std::vector<std::string>> kinds = registry.KindsOf(services);
  if (!kinds.ok()) return UsageError(kCommand, kinds.status().message());

  GatewayOptions options = GatewayOptionsFromFlags();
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
  if (const std::string port_file = absl::GetFlag(FLAGS_port_file); !port_file.empty()) {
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
