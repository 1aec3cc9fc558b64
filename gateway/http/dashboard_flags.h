#ifndef SCANFORGE_GATEWAY_HTTP_DASHBOARD_FLAGS_H_
#define SCANFORGE_GATEWAY_HTTP_DASHBOARD_FLAGS_H_

#include <string>

#include "common/cli/flag_set.h"
#include "gateway/http/dashboard.h"

namespace scanforge::http {

// --http_listen, --web_root and --http_port_file, shared by scanforge-gateway and
// `scanforge serve`.
void AddDashboardFlags(cli::FlagSet& flags, DashboardOptions* options, std::string* port_file);

// Starts the dashboard of `gateway` and writes its port to `port_file` (if set); nullptr when
// the options turn it off.
absl::StatusOr<std::unique_ptr<Dashboard>> StartDashboard(Gateway* gateway,
                                                          const DashboardOptions& options,
                                                          const std::string& port_file);

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_DASHBOARD_FLAGS_H_
