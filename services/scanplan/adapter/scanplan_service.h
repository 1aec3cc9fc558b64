#ifndef SCANFORGE_SERVICES_SCANPLAN_ADAPTER_SCANPLAN_SERVICE_H_
#define SCANFORGE_SERVICES_SCANPLAN_ADAPTER_SCANPLAN_SERVICE_H_

#include "common/jobs/service_registry.h"

namespace scanforge {

// Service "scanplan", job kind "scanplan" (params scanforge.v1.ScanplanParams): plans the scan
// stations of a floor plan (an uploaded blob or a path on the worker), or evaluates a manual
// placement, and publishes the deliverables of RunScanplanJob as the job's results. Its CLI
// command `scanforge scanplan` runs the same offline.
ServiceDefinition ScanplanService();

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_ADAPTER_SCANPLAN_SERVICE_H_
