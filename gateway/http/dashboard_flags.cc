#include "gateway/http/dashboard_flags.h"

#include "absl/strings/str_cat.h"
#include "common/util/atomic_file.h"

namespace scanforge::http {

void AddDashboardFlags(cli::FlagSet& flags, DashboardOptions* options, std::string* port_file) {
  flags.Group("Dashboard");
  flags.Add("http_listen", &options->http_listen,
            "Address of the web dashboard and its JSON API (/api/); port 0 picks a free one; "
            "empty: no dashboard.");
  flags.Add("web_root", &options->web_root,
            "Folder of the dashboard's pages (default: web/ beside the binary or in the source "
            "tree).");
  flags.Add("http_port_file", port_file,
            "Write the dashboard's port to this file once it serves (for scripts and tests).");
}

absl::StatusOr<std::unique_ptr<Dashboard>> StartDashboard(Gateway* gateway,
                                                          const DashboardOptions& options,
                                                          const std::string& port_file) {
  absl::StatusOr<std::unique_ptr<Dashboard>> dashboard = Dashboard::Start(gateway, options);
  if (!dashboard.ok() || *dashboard == nullptr || port_file.empty()) return dashboard;
  if (absl::Status s =
          WriteFileAtomically(port_file, absl::StrCat((*dashboard)->port(), "\n"), 0644);
      !s.ok()) {
    return s;
  }
  return dashboard;
}

}  // namespace scanforge::http
