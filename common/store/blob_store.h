#ifndef SCANFORGE_COMMON_STORE_BLOB_STORE_H_
#define SCANFORGE_COMMON_STORE_BLOB_STORE_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/store/rocks_database.h"
#include "common/store/store.h"
#include "common/util/clock.h"

namespace scanforge {

// What a new blob must turn out to be. An upload declares size and digest up front; a worker's
// deliverable declares neither.
struct BlobExpectation {
  int64_t size_bytes = -1;  // -1: unknown
  std::string sha256_hex;   // empty: unknown
  int64_t max_bytes = int64_t{1} << 40;
  std::string job_id;  // recorded as the writer
};

// Blobs in the `blobs` column family, cut into 1 MiB chunks so no value and no read has to hold
// a whole survey file. A blob is readable only once its info record is written, which happens in
// the same batch that drops its pending marker; a writer that fails, or a process that dies
// mid-upload, leaves only chunks under a pending marker, which RemoveIncomplete deletes.
class BlobStore {
 public:
  static constexpr size_t kChunkBytes = 1 << 20;

  BlobStore(RocksDatabase* database, Clock* clock) : database_(database), clock_(clock) {}

  // Deletes the chunks of writes that never committed. Call once after opening.
  absl::Status RemoveIncomplete();

  absl::StatusOr<std::unique_ptr<BlobWriter>> NewWriter(absl::string_view name,
                                                        absl::string_view media_type,
                                                        const BlobExpectation& expect);
  // NOT_FOUND for an unknown or uncommitted blob.
  absl::StatusOr<BlobInfo> Info(absl::string_view blob_id);
  absl::Status Read(absl::string_view blob_id, ChunkVisitor visit);
  // Blobs oldest first, after `page_token` (a blob id).
  absl::Status List(absl::string_view page_token, int page_size, std::vector<BlobInfo>* blobs,
                    std::string* next_page_token);

 private:
  friend class RocksBlobWriter;
  absl::Status Discard(const std::string& blob_id);

  RocksDatabase* database_;
  Clock* clock_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_STORE_BLOB_STORE_H_
