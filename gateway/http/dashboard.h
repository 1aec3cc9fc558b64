#ifndef SCANFORGE_GATEWAY_HTTP_DASHBOARD_H_
#define SCANFORGE_GATEWAY_HTTP_DASHBOARD_H_

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "absl/status/statusor.h"
#include "gateway/gateway.h"

namespace httplib {
class Server;
}

namespace scanforge::http {

struct DashboardOptions {
  // HOST:PORT; port 0 picks a free one (see Dashboard::port()); empty: no dashboard.
  std::string http_listen = "0.0.0.0:8080";
  // The pages (web/ of the source tree); empty: found next to the binary or in the source tree.
  std::string web_root;
};

// The web dashboard: the pages in web/ and the JSON API under /api/ (gateway/http/README.md),
// on its own HTTP port beside the gateway's gRPC one, served from the gateway's own queue,
// store, blobs and tokens.
class Dashboard {
 public:
  // nullptr (and OK) when options.http_listen is empty.
  static absl::StatusOr<std::unique_ptr<Dashboard>> Start(Gateway* gateway,
                                                          const DashboardOptions& options);
  ~Dashboard();

  int port() const { return port_; }
  const std::string& web_root() const { return web_root_; }
  // Ends event streams and stops serving; call before the gateway shuts down.
  void Shutdown();

  struct Services;  // the API's handlers' state

 private:
  Dashboard() = default;

  std::unique_ptr<Services> services_;
  std::unique_ptr<httplib::Server> server_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  std::string web_root_;
  int port_ = 0;
};

// Where the pages are: `configured` if set; else `web/` beside the binary, or in
// `share/scanforge/web` above it (an installed tree), or the source tree's `web/`.
absl::StatusOr<std::string> FindWebRoot(const std::string& configured);

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_DASHBOARD_H_
