// `scanforge health`: grpc.health.v1 Check of a gateway (or any scanforge process), for probes
// and scripts. Sends no token: health is open, so a probe needs no secret.
#include <cstdio>
#include <memory>

#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/rpc/client_flags.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "tools/cli/commands.h"
#include "tools/cli/connection.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "health";

}  // namespace

int RunHealthCommand(int argc, char** argv) {
  ConnectionFlags connection_flags;
  std::string service;
  FlagSet flags({.name = "scanforge health",
                 .summary = "checks that a server is serving; exits 0 only when it is.",
                 .usage = "[--gateway=HOST:PORT] [--service=NAME]",
                 .details = "Prints SERVING, NOT_SERVING, SERVICE_UNKNOWN or UNKNOWN. The gateway "
                            "also answers for scanforge.kind.<kind>: SERVING while a worker "
                            "serves that job kind.",
                 .example = "scanforge health --service=scanforge.kind.ground"});

  flags.Add("service", &service,
            "Service to check (e.g. scanforge.v1.JobService); empty: the whole server.");
  AddConnectionFlags(flags, &connection_flags);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (!line.args().empty()) return UsageError(kCommand, "takes no arguments");
  absl::StatusOr<ChannelOptions> options = ChannelOptionsFrom(connection_flags);
  if (!options.ok()) return Fail(kCommand, options.status());
  options->token.clear();
  absl::StatusOr<Connection> connection = Connection::Open(*options);
  if (!connection.ok()) return Fail(kCommand, connection.status());

  std::unique_ptr<grpc::health::v1::Health::Stub> stub =
      grpc::health::v1::Health::NewStub(connection->channel());
  grpc::ClientContext context;
  connection->PrepareUnary(&context);
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  grpc::health::v1::HealthCheckResponse response;
  const absl::Status status = connection->Check(stub->Check(&context, request, &response));
  // gRPC's health service answers NOT_FOUND for a service it does not know.
  if (status.code() == absl::StatusCode::kNotFound) {
    response.set_status(grpc::health::v1::HealthCheckResponse::SERVICE_UNKNOWN);
  } else if (!status.ok()) {
    return Fail(kCommand, status);
  }
  std::printf("%s\n",
              grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status()).c_str());
  return response.status() == grpc::health::v1::HealthCheckResponse::SERVING ? 0 : kExitFailure;
}

}  // namespace scanforge::cli
