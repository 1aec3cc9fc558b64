// `scanforge serve`: the embedded default. Gateway, RocksDB store and in-process workers in one
// process, nothing else to install or start, and the web dashboard on --http_listen.
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/util/atomic_file.h"
#include "common/util/signals.h"
#include "gateway/gateway_flags.h"
#include "gateway/http/dashboard_flags.h"
#include "services/all_services.h"
#include "spdlog/spdlog.h"
#include "tools/cli/commands.h"
#include "tools/cli/embedded_server.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "serve";

// Time running jobs get to finish on SIGTERM before their leases go back to the queue.
constexpr absl::Duration kShutdownGrace = absl::Seconds(30);

}  // namespace

int RunServeCommand(int argc, char** argv) {
  BlockTerminationSignals();
  EmbeddedServerOptions options;
  // A standalone gateway serves the network; the embedded server is for this machine unless
  // --listen says otherwise.
  options.gateway.listen = "127.0.0.1:50051";
  int32_t workers = 2;
  std::string port_file;
  FlagSet flags({.name = "scanforge serve",
                 .summary = "runs the gateway, the store and in-process workers in one process.",
                 .usage = "[--data_dir=DIR] [--listen=HOST:PORT] [--http_listen=HOST:PORT] "
                          "[--workers=N] [--port_file=FILE]",
                 .details =
                     "Without --tokens_file or --insecure_no_auth, the tokens are DIR/tokens, "
                     "created on first run\nwith one random token per role; clients use the "
                     "operator's with\n--token_file=DIR/operator.token. The web dashboard is on "
                     "--http_listen (http://localhost:8080).",
                 .example = "scanforge serve --data_dir=scanforge-data"});
  flags.Add("workers", &workers,
            "Jobs run at once by in-process workers; 0: none, jobs wait for external workers.");
  flags.Add("services", &options.services, "Services the in-process workers host (default: all).");
  flags.Add("port_file", &port_file,
            "Write the port served on to this file once ready (for scripts and tests).");
  AddGatewayFlags(flags, &options.gateway);
  http::DashboardOptions dashboard_options;
  std::string http_port_file;
  http::AddDashboardFlags(flags, &dashboard_options, &http_port_file);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (!line.args().empty()) return UsageError(kCommand, "takes no arguments");
  if (workers < 0) return UsageError(kCommand, "--workers: 0 or more");
  if (absl::StatusOr<std::vector<std::string>> kinds = AllServices().KindsOf(options.services);
      !kinds.ok()) {
    return UsageError(kCommand, kinds.status().message());
  }
  options.workers = workers;

  absl::StatusOr<std::unique_ptr<EmbeddedServer>> server = EmbeddedServer::Start(options);
  if (!server.ok()) return Fail(kCommand, server.status());
  Gateway* gateway = (*server)->gateway();
  absl::StatusOr<std::unique_ptr<http::Dashboard>> dashboard =
      http::StartDashboard(gateway, dashboard_options, http_port_file);
  if (!dashboard.ok()) return Fail(kCommand, dashboard.status());
  // Written once the workers and the dashboard run too, so a script that sees the port finds
  // the server ready.
  if (!port_file.empty()) {
    if (absl::Status s = WriteFileAtomically(port_file, absl::StrCat(gateway->port(), "\n"), 0644);
        !s.ok()) {
      return Fail(kCommand, s);  // the destructors stop the dashboard, the worker, the gateway
    }
  }
  spdlog::info("scanforge serve: ready on port {}; {}; stop with Ctrl-C or SIGTERM",
               gateway->port(),
               workers > 0 ? absl::StrCat(workers, " in-process job slot(s) for ",
                                          absl::StrJoin((*server)->kinds(), ","))
                           : std::string("no in-process workers"));

  const int signal_number = WaitForTerminationSignal();
  spdlog::info("scanforge serve: signal {}, stopping (running jobs get {}s)", signal_number,
               absl::ToInt64Seconds(kShutdownGrace));
  if (*dashboard != nullptr) (*dashboard)->Shutdown();
  (*server)->Stop(kShutdownGrace);
  return 0;
}

}  // namespace scanforge::cli
