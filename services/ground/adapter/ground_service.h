#ifndef SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_SERVICE_H_
#define SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_SERVICE_H_

#include "common/jobs/service_registry.h"

namespace scanforge {

// Service "ground", job kind "ground" (params scanforge.v1.GroundParams): segments a committed
// survey's floor and publishes the deliverables of RunGroundJob as the job's results. Its CLI
// command `scanforge ground` runs the same offline.
ServiceDefinition GroundService();

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_SERVICE_H_
