#ifndef SCANFORGE_SERVICES_INGEST_ADAPTER_INGEST_SERVICE_H_
#define SCANFORGE_SERVICES_INGEST_ADAPTER_INGEST_SERVICE_H_

#include "common/jobs/service_registry.h"

namespace scanforge {

// Service "ingest", job kind "ingest" (params scanforge.v1.IngestParams): tiles uploaded or
// worker-local point-cloud files into a survey, committed with the job; `ingest.json`. Its CLI
// command `scanforge ingest FILE...` runs the same on a data directory.
ServiceDefinition IngestService();

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_ADAPTER_INGEST_SERVICE_H_
