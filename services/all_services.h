#ifndef SCANFORGE_SERVICES_ALL_SERVICES_H_
#define SCANFORGE_SERVICES_ALL_SERVICES_H_

#include "worker/service_registry.h"

namespace scanforge {

// Every service this build of scanforge has, for the worker and the embedded server.
absl::Status RegisterAllServices(ServiceRegistry& registry);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_ALL_SERVICES_H_
