#ifndef SCANFORGE_COMMON_STORE_REMOTE_STORE_H_
#define SCANFORGE_COMMON_STORE_REMOTE_STORE_H_

#include <memory>

#include "common/rpc/channel.h"
#include "common/store/store.h"
#include "scanforge/v1/data.grpc.pb.h"
#include "scanforge/v1/store.grpc.pb.h"

namespace scanforge {

// The Store of a worker on another host: every call goes through the gateway, which applies the
// same fencing as for an in-process worker.
class RemoteStore : public Store {
 public:
  explicit RemoteStore(GatewayChannel channel);

  absl::StatusOr<std::optional<std::string>> Get(Family family, absl::string_view key) override;
  absl::Status Scan(Family family, absl::string_view begin, absl::string_view end,
                    ScanVisitor visit) override;
  absl::Status Write(const Fence& fence, absl::Span<const StoreWrite> writes) override;
  absl::StatusOr<std::unique_ptr<BlobWriter>> NewBlobWriter(const Fence& fence,
                                                            absl::string_view name,
                                                            absl::string_view media_type) override;
  absl::StatusOr<BlobInfo> GetBlobInfo(absl::string_view blob_id) override;
  absl::Status ReadBlob(absl::string_view blob_id, ChunkVisitor visit) override;

 private:
  GatewayChannel channel_;
  std::unique_ptr<v1::StoreService::Stub> store_;
  std::unique_ptr<v1::DataService::Stub> data_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_STORE_REMOTE_STORE_H_
