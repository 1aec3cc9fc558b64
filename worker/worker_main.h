#ifndef SCANFORGE_WORKER_WORKER_MAIN_H_
#define SCANFORGE_WORKER_WORKER_MAIN_H_

#include "common/jobs/service_registry.h"

namespace scanforge {

// The whole of a worker process over `registry`: flags, connection to the gateway, health
// server, lease loops, and a graceful stop on SIGTERM. Returns the exit code.
int RunWorkerMain(int argc, char** argv, const ServiceRegistry& registry);

}  // namespace scanforge

#endif  // SCANFORGE_WORKER_WORKER_MAIN_H_
