#ifndef SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_SERVICE_H_
#define SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_SERVICE_H_

#include "common/jobs/service_registry.h"
#include "services/collision/corridor_sources.h"

namespace scanforge {

// The corridors this process has indexed, shared by the collision jobs and the CollisionService
// it hosts (1 GiB, least recently used first out).
CorridorCache& ProcessCorridorCache();

ServiceDefinition CollisionService();

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_ADAPTER_COLLISION_SERVICE_H_
