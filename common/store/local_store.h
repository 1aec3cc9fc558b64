#ifndef SCANFORGE_COMMON_STORE_LOCAL_STORE_H_
#define SCANFORGE_COMMON_STORE_LOCAL_STORE_H_

#include "common/store/blob_store.h"
#include "common/store/fence_gate.h"
#include "common/store/rocks_database.h"
#include "common/store/store.h"

namespace scanforge {

// The Store of code running in the gateway's process: straight onto RocksDB. With a gate, every
// write must carry a current lease; without one (offline commands), writes are unfenced.
class LocalStore : public Store {
 public:
  LocalStore(RocksDatabase* database, BlobStore* blobs, FenceGate* gate)
      : database_(database), blobs_(blobs), gate_(gate) {}

  absl::StatusOr<std::optional<std::string>> Get(Family family, absl::string_view key) override;
  absl::Status Scan(Family family, absl::string_view begin, absl::string_view end,
                    ScanVisitor visit) override;
  absl::Status Write(const Fence& fence, absl::Span<const StoreWrite> writes) override;
  absl::StatusOr<std::unique_ptr<BlobWriter>> NewBlobWriter(const Fence& fence,
                                                            absl::string_view name,
                                                            absl::string_view media_type) override;
  absl::StatusOr<BlobInfo> GetBlobInfo(absl::string_view blob_id) override;
  absl::Status ReadBlob(absl::string_view blob_id, ChunkVisitor visit) override;

  // Runs `write` under `fence`, or directly when this store has no gate.
  absl::Status Fenced(const Fence& fence, absl::FunctionRef<absl::Status()> write);

 private:
  RocksDatabase* database_;
  BlobStore* blobs_;
  FenceGate* gate_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_STORE_LOCAL_STORE_H_
