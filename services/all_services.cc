#include "services/all_services.h"

#include <cstdio>
#include <cstdlib>

#include "services/checksum/adapter/checksum_service.h"
#include "services/collision/adapter/collision_service.h"
#include "services/floorplan/adapter/floorplan_service.h"
#include "services/ground/adapter/ground_service.h"
#include "services/ingest/adapter/ingest_service.h"
#include "services/scanplan/adapter/scanplan_service.h"

namespace scanforge {

const ServiceRegistry& AllServices() {
  static const ServiceRegistry* registry = [] {
    absl::StatusOr<ServiceRegistry> created = ServiceRegistry::Create({
        ChecksumService(),
        IngestService(),
        GroundService(),
        FloorplanService(),
        CollisionService(),
        ScanplanService(),
    });
    if (!created.ok()) {
      // Two services claiming one name or kind is a bug of this build, not of its input.
      std::fprintf(stderr, "scanforge: %s\n", created.status().ToString().c_str());
      std::abort();
    }
    return new ServiceRegistry(*std::move(created));
  }();
  return *registry;
}

}  // namespace scanforge
