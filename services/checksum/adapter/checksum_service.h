#ifndef SCANFORGE_SERVICES_CHECKSUM_ADAPTER_CHECKSUM_SERVICE_H_
#define SCANFORGE_SERVICES_CHECKSUM_ADAPTER_CHECKSUM_SERVICE_H_

#include "common/jobs/service_registry.h"

namespace scanforge {

// Service "checksum", job kind "checksum" (params scanforge.v1.ChecksumParams): re-reads stored
// blobs and verifies their sha256; `checksum.json`. No CLI command of its own.
ServiceDefinition ChecksumService();

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_CHECKSUM_ADAPTER_CHECKSUM_SERVICE_H_
