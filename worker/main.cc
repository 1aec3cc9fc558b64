// scanforge-worker: hosts scanforge services and runs the jobs it leases from a gateway.
#include "services/all_services.h"
#include "spdlog/spdlog.h"
#include "worker/worker_main.h"

int main(int argc, char** argv) {
  scanforge::ServiceRegistry registry;
  if (absl::Status status = scanforge::RegisterAllServices(registry); !status.ok()) {
    spdlog::critical("{}", status.ToString());
    return 2;
  }
  return scanforge::RunWorkerMain(argc, argv, registry);
}
