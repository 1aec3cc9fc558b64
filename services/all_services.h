#ifndef SCANFORGE_SERVICES_ALL_SERVICES_H_
#define SCANFORGE_SERVICES_ALL_SERVICES_H_

#include "common/jobs/service_registry.h"

namespace scanforge {

// Every service this build of scanforge has: the one list the worker, `scanforge serve`, the
// CLI (its service commands, `submit --kind`) and the gateway's known kinds are built from.
const ServiceRegistry& AllServices();

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_ALL_SERVICES_H_
