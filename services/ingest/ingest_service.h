#ifndef SCANFORGE_SERVICES_INGEST_INGEST_SERVICE_H_
#define SCANFORGE_SERVICES_INGEST_INGEST_SERVICE_H_

#include "worker/service_registry.h"

namespace scanforge {

// Service "ingest", job kind "ingest" (params scanforge.v1.IngestParams): reads uploaded or
// server-side point-cloud files into a tiled survey, committed with the job; writes ingest.json.
absl::Status RegisterIngestService(ServiceRegistry& registry);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_INGEST_SERVICE_H_
