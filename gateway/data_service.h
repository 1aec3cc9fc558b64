#ifndef SCANFORGE_GATEWAY_DATA_SERVICE_H_
#define SCANFORGE_GATEWAY_DATA_SERVICE_H_

#include "common/rpc/auth.h"
#include "common/store/blob_store.h"
#include "common/store/local_store.h"
#include "scanforge/v1/data.grpc.pb.h"

namespace scanforge {

// The writer of an operator's upload (not a worker's deliverable): `header` must declare name,
// size and SHA-256, and the blob is refused at Commit unless the bytes match them; it may not
// exceed `max_upload_bytes`. Shared by DataService.Upload and the dashboard's chunked upload.
absl::StatusOr<std::unique_ptr<BlobWriter>> NewUploadWriter(BlobStore* blobs,
                                                            const v1::UploadHeader& header,
                                                            int64_t max_upload_bytes);

// Uploads of survey files, downloads of deliverables, listings. A worker writing a deliverable
// uploads under its lease, fenced like any other store write.
class DataServiceImpl final : public v1::DataService::Service {
 public:
  DataServiceImpl(BlobStore* blobs, LocalStore* store, RocksDatabase* database,
                  const Authorizer* auth, int64_t max_upload_bytes)
      : blobs_(blobs),
        store_(store),
        database_(database),
        auth_(auth),
        max_upload_bytes_(max_upload_bytes) {}

  grpc::Status Upload(grpc::ServerContext* context, grpc::ServerReader<v1::UploadRequest>* reader,
                      v1::BlobInfo* response) override;
  grpc::Status Download(grpc::ServerContext* context, const v1::DownloadRequest* request,
                        grpc::ServerWriter<v1::DownloadChunk>* writer) override;
  grpc::Status GetBlobInfo(grpc::ServerContext* context, const v1::DownloadRequest* request,
                           v1::BlobInfo* response) override;
  grpc::Status ListBlobs(grpc::ServerContext* context, const v1::ListBlobsRequest* request,
                         v1::ListBlobsResponse* response) override;
  grpc::Status ListResults(grpc::ServerContext* context, const v1::ListResultsRequest* request,
                           v1::ListResultsResponse* response) override;

 private:
  absl::StatusOr<std::unique_ptr<BlobWriter>> OpenWriter(grpc::ServerContext* context,
                                                         const v1::UploadHeader& header);

  BlobStore* blobs_;
  LocalStore* store_;
  RocksDatabase* database_;
  const Authorizer* auth_;
  const int64_t max_upload_bytes_;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_DATA_SERVICE_H_
