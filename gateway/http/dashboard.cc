#include "gateway/http/dashboard.h"

#include <httplib.h>

#include <filesystem>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "gateway/http/api_context.h"
#include "gateway/http/http_reply.h"
#include "spdlog/spdlog.h"

namespace scanforge::http {
namespace {

// Concurrent requests, event streams included (each holds a thread while a page is open).
constexpr int kThreads = 32;
// The largest request body: an upload chunk (the pages send 4 MiB ones).
constexpr size_t kMaxBodyBytes = size_t{16} << 20;

absl::StatusOr<std::pair<std::string, int>> SplitHostPort(const std::string& listen) {
  const size_t colon = listen.rfind(':');
  int port = 0;
  if (colon == std::string::npos || !absl::SimpleAtoi(listen.substr(colon + 1), &port) ||
      port < 0 || port > 65535) {
    return absl::InvalidArgumentError(
        absl::StrCat("--http_listen: expected HOST:PORT, got '", listen, "'"));
  }
  std::string host = listen.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  return std::make_pair(host, port);
}

bool IsWebRoot(const std::filesystem::path& dir) {
  std::error_code error;
  return std::filesystem::exists(dir / "index.html", error);
}

}  // namespace

struct Dashboard::Services {
  Services(Gateway* gateway, const std::atomic<bool>* stopping)
      : open_auth(nullptr),
        jobs(gateway->queue(), &open_auth),
        data(gateway->blobs(), gateway->store(), gateway->database(), &open_auth,
             gateway->max_upload_bytes()),
        auth(gateway->auth()),
        uploads(gateway->blobs(), gateway->max_upload_bytes()),
        tiles(gateway->blobs(), gateway->data_dir() + "/dashboard-tiles"),
        api{gateway->queue(), gateway->blobs(), gateway->store(), &jobs, &data, &auth,
            &uploads,         &tiles,           stopping} {}

  // HttpAuth checks each caller with the gateway's tokens before the call reaches these.
  Authorizer open_auth;
  JobServiceImpl jobs;
  DataServiceImpl data;
  HttpAuth auth;
  UploadSessions uploads;
  MapTiles tiles;
  ApiContext api;
};

absl::StatusOr<std::string> FindWebRoot(const std::string& configured) {
  if (!configured.empty()) {
    if (!IsWebRoot(configured)) {
      return absl::NotFoundError(absl::StrCat("--web_root: no index.html in ", configured));
    }
    return configured;
  }
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  std::vector<std::filesystem::path> candidates;
  if (!error) {
    candidates.push_back(exe.parent_path() / "web");
    candidates.push_back(exe.parent_path().parent_path() / "share" / "scanforge" / "web");
  }
  candidates.push_back(SCANFORGE_SOURCE_WEB_ROOT);
  for (const std::filesystem::path& dir : candidates) {
    if (IsWebRoot(dir)) return dir.string();
  }
  return absl::NotFoundError(
      absl::StrCat("no dashboard pages (web/index.html) beside the binary or in ",
                   SCANFORGE_SOURCE_WEB_ROOT, "; give --web_root"));
}

absl::StatusOr<std::unique_ptr<Dashboard>> Dashboard::Start(Gateway* gateway,
                                                            const DashboardOptions& options) {
  if (options.http_listen.empty()) return nullptr;
  absl::StatusOr<std::pair<std::string, int>> address = SplitHostPort(options.http_listen);
  if (!address.ok()) return address.status();
  absl::StatusOr<std::string> web_root = FindWebRoot(options.web_root);
  if (!web_root.ok()) return web_root.status();

  std::unique_ptr<Dashboard> dashboard(new Dashboard());
  dashboard->web_root_ = *web_root;
  dashboard->services_ = std::make_unique<Services>(gateway, &dashboard->stopping_);
  dashboard->server_ = std::make_unique<httplib::Server>();
  httplib::Server& server = *dashboard->server_;
  server.new_task_queue = [] { return new httplib::ThreadPool(kThreads); };
  server.set_payload_max_length(kMaxBodyBytes);
  ApiContext& api = dashboard->services_->api;
  RegisterSessionApi(server, api);
  RegisterJobApi(server, api);
  RegisterEventsApi(server, api);
  RegisterDataApi(server, api);
  RegisterUploadApi(server, api);
  RegisterPipelineApi(server, api);
  // Unknown API paths answer JSON, not the pages' 404.
  server.set_error_handler([](const httplib::Request& request, httplib::Response& response) {
    if (request.path.rfind("/api/", 0) == 0 && response.status == 404 && response.body.empty()) {
      ReplyError(response, absl::NotFoundError(absl::StrCat("no API ", request.path)));
      response.status = 404;
    }
  });
  // The pages hold no data: only the API needs a token. A page may not be framed elsewhere.
  if (!server.set_mount_point("/", dashboard->web_root_,
                              {{"X-Frame-Options", "DENY"},
                               {"X-Content-Type-Options", "nosniff"},
                               {"Cache-Control", "no-cache"}})) {
    return absl::NotFoundError(absl::StrCat("cannot serve ", dashboard->web_root_));
  }
  server.set_file_extension_and_mimetype_mapping("js", "text/javascript");

  if (address->second == 0) {
    dashboard->port_ = server.bind_to_any_port(address->first);
  } else if (server.bind_to_port(address->first, address->second)) {
    dashboard->port_ = address->second;
  }
  if (dashboard->port_ <= 0) {
    return absl::UnavailableError(
        absl::StrCat("--http_listen: cannot listen on ", options.http_listen));
  }
  dashboard->thread_ = std::thread([&server] { server.listen_after_bind(); });
  spdlog::info("dashboard on http port {} (pages from {})", dashboard->port_, dashboard->web_root_);
  return dashboard;
}

void Dashboard::Shutdown() {
  if (server_ == nullptr || stopping_.exchange(true)) return;
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

Dashboard::~Dashboard() { Shutdown(); }

}  // namespace scanforge::http
