#include "gateway/gateway.h"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/resource_quota.h>
#include <grpcpp/server_builder.h>

#include <filesystem>

#include "absl/strings/str_cat.h"
#include "common/rpc/channel.h"
#include "gateway/data_service.h"
#include "gateway/job_service.h"
#include "gateway/store_service.h"
#include "gateway/survey_edit_service.h"
#include "gateway/worker_service.h"
#include "spdlog/spdlog.h"

namespace scanforge {
namespace {

// grpc.health.v1 service name of a job kind: SERVING while a live worker serves the kind.
constexpr absl::string_view kKindHealthPrefix = "scanforge.kind.";

}  // namespace

absl::StatusOr<std::unique_ptr<Gateway>> Gateway::Start(const GatewayOptions& options) {
  std::unique_ptr<Gateway> gateway(new Gateway());
  if (!options.insecure_no_auth) {
    if (options.tokens_file.empty()) {
      return absl::InvalidArgumentError(
          "--tokens_file is required (or --insecure_no_auth to accept every call)");
    }
    absl::StatusOr<TokenTable> tokens = TokenTable::LoadFile(options.tokens_file);
    if (!tokens.ok()) return tokens.status();
    gateway->tokens_ = *std::move(tokens);
  }
  gateway->auth_ =
      std::make_unique<Authorizer>(gateway->tokens_.has_value() ? &*gateway->tokens_ : nullptr);
  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> credentials =
      MakeServerCredentials(options.tls_cert_file, options.tls_key_file);
  if (!credentials.ok()) return credentials.status();

  std::error_code error;
  std::filesystem::create_directories(options.data_dir, error);
  if (error) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot create data directory ", options.data_dir, ": ", error.message()));
  }
  absl::StatusOr<std::unique_ptr<RocksDatabase>> database =
      RocksDatabase::Open(options.data_dir + "/db", options.database);
  if (!database.ok()) return database.status();
  gateway->database_ = *std::move(database);
  gateway->blobs_ = std::make_unique<BlobStore>(gateway->database_.get(), Clock::Real());
  if (absl::Status s = gateway->blobs_->RemoveIncomplete(); !s.ok()) return s;
  absl::StatusOr<std::unique_ptr<JobQueue>> queue =
      JobQueue::Open(gateway->database_.get(), gateway->blobs_.get(), options.queue, Clock::Real());
  if (!queue.ok()) return queue.status();
  gateway->queue_ = *std::move(queue);
  gateway->store_ = std::make_unique<LocalStore>(gateway->database_.get(), gateway->blobs_.get(),
                                                 gateway->queue_.get());

  const Authorizer* auth = gateway->auth_.get();
  gateway->services_.push_back(std::make_unique<JobServiceImpl>(gateway->queue_.get(), auth));
  gateway->services_.push_back(std::make_unique<WorkerServiceImpl>(gateway->queue_.get(), auth));
  gateway->services_.push_back(
      std::make_unique<DataServiceImpl>(gateway->blobs_.get(), gateway->store_.get(),
                                        gateway->database_.get(), auth, options.max_upload_bytes));
  gateway->services_.push_back(std::make_unique<StoreServiceImpl>(gateway->store_.get(), auth));
  gateway->edit_store_ =
      std::make_unique<LocalStore>(gateway->database_.get(), gateway->blobs_.get(), nullptr);
  gateway->editor_ = std::make_unique<SurveyEditor>(gateway->edit_store_.get(),
                                                    options.floor_source, Clock::Real());
  gateway->services_.push_back(
      std::make_unique<SurveyEditServiceImpl>(gateway->editor_.get(), auth));
  for (const RpcServiceFactory& make : options.rpc_services) {
    gateway->services_.push_back(make(gateway->store_.get(), auth));
  }

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  builder.AddListeningPort(options.listen, *credentials, &gateway->port_);
  builder.SetMaxReceiveMessageSize(kMaxMessageBytes);
  builder.SetMaxSendMessageSize(kMaxMessageBytes);
  // Keep polling threads alive between calls: the default lets them exit and be re-created
  // about once per job, which cost ~15 % of queue throughput in bench/jobs_bench.
  builder.SetSyncServerOption(grpc::ServerBuilder::SyncServerOption::MIN_POLLERS, 4);
  builder.SetSyncServerOption(grpc::ServerBuilder::SyncServerOption::MAX_POLLERS, 32);
  for (const auto& service : gateway->services_) builder.RegisterService(service.get());
  if (!options.forwarded_rpc_services.empty()) {
    gateway->forwarder_ = std::make_unique<RpcForwarder>(options.forwarded_rpc_services,
                                                         &gateway->queue_->roster(), auth);
    builder.RegisterCallbackGenericService(gateway->forwarder_.get());
  }
  gateway->server_ = builder.BuildAndStart();
  if (gateway->server_ == nullptr || gateway->port_ == 0) {
    return absl::UnavailableError(absl::StrCat("cannot listen on ", options.listen));
  }
  if (grpc::HealthCheckServiceInterface* health = gateway->server_->GetHealthCheckService()) {
    gateway->queue_->SetServedListener([health](const std::string& kind, bool served) {
      health->SetServingStatus(absl::StrCat(kKindHealthPrefix, kind), served);
    });
  }
  gateway->reaper_interval_ms_ = options.reaper_interval_ms;
  gateway->max_upload_bytes_ = options.max_upload_bytes;
  gateway->data_dir_ = options.data_dir;
  gateway->reaper_ = std::thread([g = gateway.get()] { g->ReapLeases(); });
  spdlog::info("gateway listening on port {} (data in {}, auth {}, tls {})", gateway->port_,
               options.data_dir, gateway->tokens_.has_value() ? "on" : "OFF",
               options.tls_cert_file.empty() ? "off" : "on");
  return gateway;
}

void Gateway::ReapLeases() {
  while (!stop_.WaitForNotificationWithTimeout(absl::Milliseconds(reaper_interval_ms_))) {
    absl::StatusOr<int> expired = queue_->ExpireLeases();
    if (!expired.ok()) {
      spdlog::error("expiring leases: {}", expired.status().ToString());
    } else if (*expired > 0) {
      spdlog::warn("{} lease(s) expired; their jobs were put back or failed", *expired);
    }
  }
}

void Gateway::Shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  stop_.Notify();
  if (reaper_.joinable()) reaper_.join();
  // Long polls and watch streams return once the queue shuts down; then the server can drain.
  queue_->Shutdown();
  // In-process workers may still announce themselves; the health service goes with the server.
  queue_->SetServedListener(nullptr);
  server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
  server_->Wait();
}

void Gateway::Wait() { server_->Wait(); }

Gateway::~Gateway() {
  if (server_ != nullptr) Shutdown();
}

}  // namespace scanforge
