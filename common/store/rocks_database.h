#ifndef SCANFORGE_COMMON_STORE_ROCKS_DATABASE_H_
#define SCANFORGE_COMMON_STORE_ROCKS_DATABASE_H_

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/store/store.h"
#include "rocksdb/db.h"

namespace scanforge {

// Column families of the gateway's database.
enum class Column {
  kSurveys,
  kScans,
  kTiles,
  kResults,
  kBlobs,
  kJobs,         // job id -> Job, every job ever submitted
  kQueue,        // job id -> "", only the jobs not yet finished
  kIdempotency,  // idempotency key -> job id
};
inline constexpr int kColumnCount = 8;

struct RocksDatabaseOptions {
  // fsync the WAL on every write. Off, a committed write survives a crash of the process
  // (kill -9) but not of the machine.
  bool sync_writes = false;
  size_t block_cache_bytes = 256 << 20;
};

// The RocksDB database with scanforge's column families, opened or created.
class RocksDatabase {
 public:
  static absl::StatusOr<std::unique_ptr<RocksDatabase>> Open(const std::string& path,
                                                             const RocksDatabaseOptions& options);
  ~RocksDatabase();
  RocksDatabase(const RocksDatabase&) = delete;
  RocksDatabase& operator=(const RocksDatabase&) = delete;

  rocksdb::DB* db() { return db_.get(); }
  rocksdb::ColumnFamilyHandle* handle(Column column) { return handles_[static_cast<int>(column)]; }

  absl::Status Write(rocksdb::WriteBatch* batch);
  absl::StatusOr<std::optional<std::string>> Get(Column column, absl::string_view key);
  // Visits [begin, end) with both bounds set on the iterator, so a scan never walks past its
  // range over tombstones. Scans of kTiles leave the checking of what they read to the reader
  // (common/survey/survey_reader.h); Get always verifies.
  absl::Status Scan(Column column, absl::string_view begin, absl::string_view end,
                    ScanVisitor visit);

  static Column ColumnOf(Family family);

 private:
  RocksDatabase() = default;

  std::unique_ptr<rocksdb::DB> db_;
  std::array<rocksdb::ColumnFamilyHandle*, kColumnCount> handles_{};
  rocksdb::ColumnFamilyHandle* default_handle_ = nullptr;
  rocksdb::WriteOptions write_options_;
};

// A RocksDB status as absl::Status, prefixed with what was being done.
absl::Status FromRocksStatus(const rocksdb::Status& status, absl::string_view what);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_STORE_ROCKS_DATABASE_H_
