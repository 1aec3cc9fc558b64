#ifndef SCANFORGE_GATEWAY_GATEWAY_FLAGS_H_
#define SCANFORGE_GATEWAY_GATEWAY_FLAGS_H_

#include "common/cli/flag_set.h"
#include "gateway/gateway.h"

namespace scanforge {

// The gateway's flags (--listen, --data_dir, --tokens_file, --tls_cert, --lease_ms, ...), bound
// to `options`, shared by scanforge-gateway and the embedded `scanforge serve`.
void AddGatewayFlags(cli::FlagSet& flags, GatewayOptions* options);

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_GATEWAY_FLAGS_H_
