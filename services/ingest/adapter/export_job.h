#ifndef SCANFORGE_SERVICES_INGEST_ADAPTER_EXPORT_JOB_H_
#define SCANFORGE_SERVICES_INGEST_ADAPTER_EXPORT_JOB_H_

#include "common/jobs/service_registry.h"

namespace scanforge {

// Job kind "export" (params scanforge.v1.ExportParams) of the ingest service: a stored survey as
// a point-cloud file, less its cleaned and moving points (or with them classified), as the
// job's result; `export.json` reports what was written.
JobKind ExportJobKind();

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_ADAPTER_EXPORT_JOB_H_
