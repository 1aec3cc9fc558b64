#ifndef SCANFORGE_TOOLS_CLI_EMBEDDED_SERVER_H_
#define SCANFORGE_TOOLS_CLI_EMBEDDED_SERVER_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "gateway/gateway.h"
#include "gateway/local_job_broker.h"
#include "tools/cli/serve_tokens.h"
#include "worker/worker.h"

namespace scanforge::cli {

struct EmbeddedServerOptions {
  GatewayOptions gateway;
  int workers = 2;                    // jobs run at once in this process; 0: none
  std::vector<std::string> services;  // hosted by the in-process workers; empty: all
};

// The embedded default: a gateway, its store and in-process workers in this process, as
// `scanforge serve` runs them and `scanforge process` starts them for one run.
class EmbeddedServer {
 public:
  // Without a tokens file or --insecure_no_auth, the tokens of the data directory (created on
  // first use). INVALID_ARGUMENT for an unknown service.
  static absl::StatusOr<std::unique_ptr<EmbeddedServer>> Start(EmbeddedServerOptions options);
  ~EmbeddedServer();

  Gateway* gateway() { return gateway_.get(); }
  // The tokens file it checks calls against and the operator's token file (may be empty).
  const ServeTokens& tokens() const { return tokens_; }
  const std::vector<std::string>& kinds() const { return kinds_; }
  int workers() const { return workers_; }

  // Running jobs get `grace` to finish before their leases go back to the queue; then the
  // gateway shuts down.
  void Stop(absl::Duration grace);

 private:
  EmbeddedServer() = default;

  ServeTokens tokens_;
  std::vector<std::string> kinds_;
  int workers_ = 0;
  std::unique_ptr<Gateway> gateway_;
  std::unique_ptr<LocalJobBroker> broker_;
  std::optional<Worker> worker_;
  bool stopped_ = false;
};

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_EMBEDDED_SERVER_H_
