#ifndef SCANFORGE_SERVICES_CHECKSUM_CHECKSUM_SERVICE_H_
#define SCANFORGE_SERVICES_CHECKSUM_CHECKSUM_SERVICE_H_

#include "worker/service_registry.h"

namespace scanforge {

// Service "checksum", job kind "checksum": reads stored blobs back end to end and compares
// their SHA-256 with the one recorded when they were written. The report says which blobs are
// intact; a damaged blob is a finding of the job, not a failure of it.
absl::Status RegisterChecksumService(ServiceRegistry& registry);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_CHECKSUM_CHECKSUM_SERVICE_H_
