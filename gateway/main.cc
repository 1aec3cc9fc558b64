// scanforge-gateway: the public endpoint, job queue and RocksDB store.
#include "absl/strings/str_cat.h"
#include "common/cli/flag_set.h"
#include "common/util/atomic_file.h"
#include "common/util/signals.h"
#include "gateway/gateway_flags.h"
#include "gateway/http/dashboard_flags.h"
#include "services/all_services.h"
#include "services/ground/adapter/ground_floor_source.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  scanforge::BlockTerminationSignals();
  scanforge::GatewayOptions options;
  std::string port_file;
  scanforge::cli::FlagSet flags(
      {.name = "scanforge-gateway",
       .summary = "job queue, store and public API of scanforge.",
       .usage = "--tokens_file=FILE [--data_dir=DIR] [--listen=HOST:PORT] [flags]",
       .example = "scanforge-gateway --tokens_file=/etc/scanforge/tokens --data_dir=/var/lib/sf"});
  scanforge::AddGatewayFlags(flags, &options);
  scanforge::http::DashboardOptions dashboard_options;
  std::string http_port_file;
  scanforge::http::AddDashboardFlags(flags, &dashboard_options, &http_port_file);
  flags.Add("port_file", &port_file,
            "Write the port served on to this file once listening (for scripts and tests).");
  const scanforge::cli::ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (!line.args().empty()) {
    spdlog::critical("scanforge-gateway takes no arguments (got '{}')", line.args()[0]);
    return 2;
  }
  const scanforge::ServiceRegistry& registry = scanforge::AllServices();
  options.queue.known_kinds = registry.kinds();
  // The gateway hosts no service: every interactive one is answered by the workers.
  options.forwarded_rpc_services = scanforge::ForwardedRpcServicesOf(registry.Hosted({}));
  options.floor_source = scanforge::GroundFloorSource();
  absl::StatusOr<std::unique_ptr<scanforge::Gateway>> gateway = scanforge::Gateway::Start(options);
  if (!gateway.ok()) {
    spdlog::critical("gateway: {}", gateway.status().ToString());
    return 1;
  }
  absl::StatusOr<std::unique_ptr<scanforge::http::Dashboard>> dashboard =
      scanforge::http::StartDashboard(gateway->get(), dashboard_options, http_port_file);
  if (!dashboard.ok()) {
    spdlog::critical("dashboard: {}", dashboard.status().ToString());
    return 1;
  }
  if (!port_file.empty()) {
    absl::Status written =
        scanforge::WriteFileAtomically(port_file, absl::StrCat((*gateway)->port(), "\n"), 0644);
    if (!written.ok()) {
      spdlog::critical("{}", written.ToString());
      return 1;
    }
  }
  scanforge::WaitForTerminationSignal();
  spdlog::info("gateway: shutting down");
  if (*dashboard != nullptr) (*dashboard)->Shutdown();
  (*gateway)->Shutdown();
  return 0;
}
