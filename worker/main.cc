// scanforge-worker: hosts scanforge services and runs the jobs it leases from a gateway.
#include "services/all_services.h"
#include "worker/worker_main.h"

int main(int argc, char** argv) {
  return scanforge::RunWorkerMain(argc, argv, scanforge::AllServices());
}
