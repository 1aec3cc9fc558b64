#ifndef SCANFORGE_GATEWAY_GATEWAY_H_
#define SCANFORGE_GATEWAY_GATEWAY_H_

#include <grpcpp/server.h>

#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "absl/status/statusor.h"
#include "absl/synchronization/notification.h"
#include "common/jobs/service_registry.h"
#include "common/rpc/auth.h"
#include "common/store/blob_store.h"
#include "common/store/local_store.h"
#include "common/store/rocks_database.h"
#include "common/survey/survey_editor.h"
#include "gateway/job_queue.h"
#include "gateway/rpc_forwarder.h"

namespace scanforge {

struct GatewayOptions {
  std::string listen = "0.0.0.0:50051";  // port 0 picks a free one; see Gateway::port()
  std::string data_dir = "scanforge-data";
  // Bearer tokens; required unless insecure_no_auth.
  std::string tokens_file;
  bool insecure_no_auth = false;
  std::string tls_cert_file;
  std::string tls_key_file;
  int64_t max_upload_bytes = int64_t{64} << 30;
  int64_t reaper_interval_ms = 200;
  JobQueueOptions queue;
  RocksDatabaseOptions database;
  // Interactive services of the services hosted in this process (`scanforge serve`), served on
  // the gateway's port on its store and tokens.
  std::vector<RpcServiceFactory> rpc_services;
  // Interactive services hosted by external workers: their calls are forwarded to them.
  std::vector<ForwardedRpcService> forwarded_rpc_services;
  // Where SurveyEditService takes the floor of relative cleaning records from (the ground
  // service's results); empty: such records are refused.
  FloorSource floor_source;
};

// The gateway: the RocksDB store, the job queue and the public and internal gRPC services
// (plus grpc.health.v1 and server reflection) on one port.
class Gateway {
 public:
  static absl::StatusOr<std::unique_ptr<Gateway>> Start(const GatewayOptions& options);
  ~Gateway();

  int port() const { return port_; }
  JobQueue* queue() { return queue_.get(); }
  // The store for workers running in this process.
  LocalStore* store() { return store_.get(); }
  // What the dashboard's HTTP API (gateway/http) serves from, beside the gRPC services.
  const Authorizer* auth() const { return auth_.get(); }
  BlobStore* blobs() { return blobs_.get(); }
  RocksDatabase* database() { return database_.get(); }
  int64_t max_upload_bytes() const { return max_upload_bytes_; }
  const std::string& data_dir() const { return data_dir_; }

  // Stops accepting calls, ends streams and long polls, and closes the database.
  void Shutdown();
  void Wait();

 private:
  Gateway() = default;
  void ReapLeases();

  std::optional<TokenTable> tokens_;
  std::unique_ptr<Authorizer> auth_;
  std::unique_ptr<RocksDatabase> database_;
  std::unique_ptr<BlobStore> blobs_;
  std::unique_ptr<JobQueue> queue_;
  std::unique_ptr<LocalStore> store_;
  // The gateway's own writes (survey edits), which no job's lease fences.
  std::unique_ptr<LocalStore> edit_store_;
  std::unique_ptr<SurveyEditor> editor_;
  std::vector<std::unique_ptr<grpc::Service>> services_;
  std::unique_ptr<RpcForwarder> forwarder_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  int64_t max_upload_bytes_ = 0;
  std::string data_dir_;
  int64_t reaper_interval_ms_ = 200;
  absl::Notification stop_;
  std::thread reaper_;
  bool shut_down_ = false;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_GATEWAY_H_
