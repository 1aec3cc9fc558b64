#ifndef SCANFORGE_SERVICES_FLOORPLAN_ADAPTER_FLOORPLAN_SERVICE_H_
#define SCANFORGE_SERVICES_FLOORPLAN_ADAPTER_FLOORPLAN_SERVICE_H_

#include "common/jobs/service_registry.h"

namespace scanforge {

// Job kind "floorplan" (v1::FloorplanParams) and the `scanforge floorplan` command.
ServiceDefinition FloorplanService();

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_ADAPTER_FLOORPLAN_SERVICE_H_
