#ifndef SCANFORGE_GATEWAY_GATEWAY_FLAGS_H_
#define SCANFORGE_GATEWAY_GATEWAY_FLAGS_H_

#include "gateway/gateway.h"

namespace scanforge {

// The gateway's flags (--listen, --data_dir, --tokens_file, --tls_cert, --lease_ms, ...), shared
// by scanforge-gateway and the embedded `scanforge serve`.
GatewayOptions GatewayOptionsFromFlags();

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_GATEWAY_FLAGS_H_
