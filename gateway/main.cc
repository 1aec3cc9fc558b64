// scanforge-gateway: the public endpoint, job queue and RocksDB store.
#include <cstdio>

#include "absl/flags/flag.h"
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
    // Written whole then renamed, so a reader never sees a partial number.
    const std::string partial = port_file + ".partial";
    FILE* f = std::fopen(partial.c_str(), "w");
    if (f == nullptr || std::fprintf(f, "%d\n", (*gateway)->port()) < 0 || std::fclose(f) != 0 ||
        std::rename(partial.c_str(), port_file.c_str()) != 0) {
      spdlog::critical("cannot write {}", port_file);
      return 1;
    }
  }
  scanforge::WaitForTerminationSignal();
  spdlog::info("gateway: shutting down");
  (*gateway)->Shutdown();
  return 0;
}
