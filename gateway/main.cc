// scanforge-gateway: the public endpoint, job queue and RocksDB store.
#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "common/util/atomic_file.h"
#include "common/util/flags.h"
#include "common/util/signals.h"
#include "gateway/gateway_flags.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, port_file, "",
          "Write the port served on to this file once listening (for scripts and tests).");

int main(int argc, char** argv) {
  scanforge::BlockTerminationSignals();
  scanforge::ParseFlags(argc, argv,
                        "scanforge-gateway: job queue, store and public API of scanforge.\n"
                        "Usage: scanforge-gateway --tokens_file=FILE [--data_dir=DIR] ...",
                        {"gateway/main.cc", "gateway/gateway_flags.cc"});
  absl::StatusOr<std::unique_ptr<scanforge::Gateway>> gateway =
      scanforge::Gateway::Start(scanforge::GatewayOptionsFromFlags());
  if (!gateway.ok()) {
    spdlog::critical("gateway: {}", gateway.status().ToString());
    return 1;
  }
  if (const std::string port_file = absl::GetFlag(FLAGS_port_file); !port_file.empty()) {
    absl::Status written =
        scanforge::WriteFileAtomically(port_file, absl::StrCat((*gateway)->port(), "\n"), 0644);
    if (!written.ok()) {
      spdlog::critical("{}", written.ToString());
      return 1;
    }
  }
  scanforge::WaitForTerminationSignal();
  spdlog::info("gateway: shutting down");
  (*gateway)->Shutdown();
  return 0;
}
