#include "services/all_services.h"

#include "services/checksum/checksum_service.h"

namespace scanforge {

absl::Status RegisterAllServices(ServiceRegistry& registry) {
  return RegisterChecksumService(registry);
}

}  // namespace scanforge
