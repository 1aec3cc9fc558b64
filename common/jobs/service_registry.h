#ifndef SCANFORGE_COMMON_JOBS_SERVICE_REGISTRY_H_
#define SCANFORGE_COMMON_JOBS_SERVICE_REGISTRY_H_

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/jobs/job_context.h"

namespace grpc {
class Service;
}

namespace scanforge {

class Authorizer;

// Runs one job. OK completes it with the context's results. An error fails the attempt:
// INVALID_ARGUMENT, NOT_FOUND, FAILED_PRECONDITION, OUT_OF_RANGE, DATA_LOSS, UNIMPLEMENTED and
// PERMISSION_DENIED say the input is at fault and end the job; any other code is retried.
using JobHandler = std::function<absl::Status(JobContext&)>;

// One job kind of a service.
struct JobKind {
  std::string kind;  // as submitted: "ground"
  // Its params message: the one place for each parameter's name, default and doc (see
  // scanforge/v1/options.proto). The CLI, `submit --params` and the dashboard read it.
  const google::protobuf::Descriptor* params = nullptr;
  JobHandler run;
  // Checks params (a message of type `params`) as the handler reads them, so that a submission
  // through the dashboard is refused at once, naming the field, rather than failing later as a
  // job. nullptr: no check beyond the params' type.
  absl::Status (*check_params)(const google::protobuf::Message& params) = nullptr;
};

// A JobKind::check_params from the service's own `FromParams(const P&)` (the function its
// handler reads the params with).
template <typename P, auto FromParams>
absl::Status CheckParamsWith(const google::protobuf::Message& params) {
  return FromParams(static_cast<const P&>(params)).status();
}

// A service's command of the `scanforge` CLI, run offline on local files or a data directory.
// `run` takes the arguments after the command name, argv[0] = "scanforge <name>", and returns the
// exit code (0 done, 1 failed, 2 usage error).
struct ServiceCommand {
  std::string name;
  std::string summary;
  int (*run)(int argc, char** argv) = nullptr;
};

// A service's interactive gRPC service (beside its jobs), made once by each process that hosts
// the service: on the surveys of `store`, checking callers with `auth` (nullptr: every call is
// allowed, for a host that is reached only through an authenticating one).
using RpcServiceFactory =
    std::function<std::unique_ptr<grpc::Service>(Store* store, const Authorizer* auth)>;

// Everything the worker, `scanforge serve`, the CLI and the gateway know of a service.
struct ServiceDefinition {
  std::string name;  // as in --services
  std::string summary;
  std::vector<JobKind> kinds;
  std::optional<ServiceCommand> command = std::nullopt;
  // Empty for services with jobs only. `scanforge serve` registers it on its gateway's port for
  // the services its in-process workers host (services/README.md, "Interactive services").
  RpcServiceFactory rpc_service = nullptr;
  // The full name of the gRPC service rpc_service makes ("scanforge.v1.CollisionService"): a
  // gateway that does not host the service forwards the calls of its methods to a worker that
  // does (services/README.md, "Interactive services").
  std::string rpc_service_name = {};
};

// The services one binary hosts.
class ServiceRegistry {
 public:
  // INVALID_ARGUMENT if a service name or a job kind appears twice, or a kind has no handler.
  static absl::StatusOr<ServiceRegistry> Create(std::vector<ServiceDefinition> services);

  // The kinds of `services` (every service when empty); INVALID_ARGUMENT naming an unknown one.
  absl::StatusOr<std::vector<std::string>> KindsOf(const std::vector<std::string>& services) const;
  // nullptr for a kind no service runs.
  const JobKind* FindKind(const std::string& kind) const;
  const JobHandler* Find(const std::string& kind) const;

  const std::vector<ServiceDefinition>& services() const { return services_; }
  // The definitions of `services` (every service when empty), as --services selects them; call
  // after KindsOf has checked the names.
  std::vector<const ServiceDefinition*> Hosted(const std::vector<std::string>& services) const;
  std::vector<std::string> service_names() const;
  std::vector<std::string> kinds() const;

 private:
  std::vector<ServiceDefinition> services_;
};

// Whether a handler's error may go away on retry.
bool IsRetryable(const absl::Status& status);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_JOBS_SERVICE_REGISTRY_H_
