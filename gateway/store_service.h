#ifndef SCANFORGE_GATEWAY_STORE_SERVICE_H_
#define SCANFORGE_GATEWAY_STORE_SERVICE_H_

#include "common/rpc/auth.h"
#include "common/store/local_store.h"
#include "scanforge/v1/store.grpc.pb.h"

namespace scanforge {

// Internal: the Store API for workers on other hosts. Worker tokens only.
class StoreServiceImpl final : public v1::StoreService::Service {
 public:
  StoreServiceImpl(LocalStore* store, const Authorizer* auth) : store_(store), auth_(auth) {}

  grpc::Status Get(grpc::ServerContext* context, const v1::StoreGetRequest* request,
                   v1::StoreGetResponse* response) override;
  grpc::Status Scan(grpc::ServerContext* context, const v1::StoreScanRequest* request,
                    grpc::ServerWriter<v1::StoreScanResponse>* writer) override;
  grpc::Status Write(grpc::ServerContext* context, const v1::StoreWriteRequest* request,
                     v1::StoreWriteResponse* response) override;

 private:
  LocalStore* store_;
  const Authorizer* auth_;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_STORE_SERVICE_H_
