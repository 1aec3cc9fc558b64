#include "gateway/store_service.h"

#include <vector>

#include "common/rpc/status.h"
#include "common/store/proto_convert.h"

namespace scanforge {
namespace {

// A scan response is sent once it holds this many bytes.
constexpr size_t kScanBatchBytes = 1 << 20;

}  // namespace

grpc::Status StoreServiceImpl::Get(grpc::ServerContext* context, const v1::StoreGetRequest* request,
                                   v1::StoreGetResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kWorker); !s.ok()) return ToGrpcStatus(s);
  absl::StatusOr<Family> family = FromProto(request->family());
  if (!family.ok()) return ToGrpcStatus(family.status());
  absl::StatusOr<std::optional<std::string>> value = store_->Get(*family, request->key());
  if (!value.ok()) return ToGrpcStatus(value.status());
  response->set_found(value->has_value());
  if (value->has_value()) response->set_value(**std::move(value));
  return grpc::Status::OK;
}

grpc::Status StoreServiceImpl::Scan(grpc::ServerContext* context,
                                    const v1::StoreScanRequest* request,
                                    grpc::ServerWriter<v1::StoreScanResponse>* writer) {
  if (absl::Status s = auth_->Check(context, Role::kWorker); !s.ok()) return ToGrpcStatus(s);
  absl::StatusOr<Family> family = FromProto(request->family());
  if (!family.ok()) return ToGrpcStatus(family.status());
  v1::StoreScanResponse batch;
  size_t batch_bytes = 0;
  int64_t sent = 0;
  bool client_gone = false;
  absl::Status status = store_->Scan(*family, request->begin(), request->end(),
                                     [&](absl::string_view key, absl::string_view value) {
                                       if (request->limit() > 0 && sent == request->limit())
                                         return false;
                                       v1::StoreEntry* entry = batch.add_entries();
                                       entry->set_key(std::string(key));
                                       entry->set_value(std::string(value));
                                       ++sent;
                                       batch_bytes += key.size() + value.size();
                                       if (batch_bytes >= kScanBatchBytes) {
                                         if (!writer->Write(batch)) {
                                           client_gone = true;
                                           return false;
                                         }
                                         batch.Clear();
                                         batch_bytes = 0;
                                       }
                                       return true;
                                     });
  if (!status.ok()) return ToGrpcStatus(status);
  if (!client_gone && batch.entries_size() > 0) writer->Write(batch);
  return grpc::Status::OK;
}

grpc::Status StoreServiceImpl::Write(grpc::ServerContext* context,
                                     const v1::StoreWriteRequest* request,
                                     v1::StoreWriteResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kWorker); !s.ok()) return ToGrpcStatus(s);
  std::vector<StoreWrite> writes;
  writes.reserve(request->writes_size());
  for (const v1::StoreWrite& write : request->writes()) {
    absl::StatusOr<StoreWrite> converted = FromProto(write);
    if (!converted.ok()) return ToGrpcStatus(converted.status());
    writes.push_back(*std::move(converted));
  }
  return ToGrpcStatus(store_->Write(Fence{request->job_id(), request->lease_epoch()}, writes));
}

}  // namespace scanforge
