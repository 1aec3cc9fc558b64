#ifndef SCANFORGE_COMMON_STORE_STORE_H_
#define SCANFORGE_COMMON_STORE_STORE_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/types/span.h"

namespace scanforge {

// The key spaces services read and write. Jobs and the queue are the gateway's own and are not
// reachable through a Store.
enum class Family { kSurveys, kScans, kTiles, kResults };

// The lease a write is made under. A write whose lease is no longer the job's current one is
// refused, so a worker that lost its lease cannot overwrite the work of the one that has it.
// An empty job id is an unfenced write, allowed only by a local store without a queue (offline
// commands).
struct Fence {
  std::string job_id;
  uint64_t epoch = 0;
};

struct StoreWrite {
  Family family = Family::kSurveys;
  std::string key;
  std::string value;
  bool erase = false;
};

struct BlobInfo {
  std::string id;
  std::string name;
  int64_t size_bytes = 0;
  std::string sha256_hex;
  std::string media_type;
  int64_t created_ms = 0;
  std::string job_id;
};

// Receives a blob's bytes in order; Commit makes it readable. A writer destroyed without a
// successful Commit leaves nothing behind.
class BlobWriter {
 public:
  virtual ~BlobWriter() = default;
  virtual absl::Status Append(absl::string_view data) = 0;
  virtual absl::StatusOr<BlobInfo> Commit() = 0;
};

// Called with key and value for each entry in order; return false to stop.
using ScanVisitor = absl::FunctionRef<bool(absl::string_view key, absl::string_view value)>;
// Called with each chunk of a blob in order.
using ChunkVisitor = absl::FunctionRef<absl::Status(absl::string_view chunk)>;

// What services see of storage: a RocksDB store in the gateway's process, or the same API over
// gRPC from a worker on another host.
class Store {
 public:
  virtual ~Store() = default;

  virtual absl::StatusOr<std::optional<std::string>> Get(Family family, absl::string_view key) = 0;
  // Entries with keys in [begin, end); an empty end means no upper bound.
  virtual absl::Status Scan(Family family, absl::string_view begin, absl::string_view end,
                            ScanVisitor visit) = 0;
  // All writes apply or none do.
  virtual absl::Status Write(const Fence& fence, absl::Span<const StoreWrite> writes) = 0;

  virtual absl::StatusOr<std::unique_ptr<BlobWriter>> NewBlobWriter(
      const Fence& fence, absl::string_view name, absl::string_view media_type) = 0;
  virtual absl::StatusOr<BlobInfo> GetBlobInfo(absl::string_view blob_id) = 0;
  virtual absl::Status ReadBlob(absl::string_view blob_id, ChunkVisitor visit) = 0;

  // Convenience over NewBlobWriter for deliverables that fit in memory.
  absl::StatusOr<BlobInfo> PutBlob(const Fence& fence, absl::string_view name,
                                   absl::string_view media_type, absl::string_view data);
  // Convenience over ReadBlob.
  absl::StatusOr<std::string> ReadBlobToString(absl::string_view blob_id);
};

// The end of the key range that holds exactly the keys starting with `prefix`.
std::string PrefixEnd(absl::string_view prefix);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_STORE_STORE_H_
