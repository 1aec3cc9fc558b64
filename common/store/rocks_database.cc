#include "common/store/rocks_database.h"

#include <vector>

#include "absl/strings/str_cat.h"
#include "rocksdb/table.h"
#include "rocksdb/utilities/table_properties_collectors.h"

namespace scanforge {
namespace {

constexpr std::array<const char*, kColumnCount> kColumnNames = {
    "surveys", "scans", "tiles", "results", "blobs", "jobs", "queue", "idempotency"};

rocksdb::ColumnFamilyOptions OptionsFor(Column column,
                                        const std::shared_ptr<rocksdb::Cache>& cache) {
  rocksdb::ColumnFamilyOptions options;
  rocksdb::BlockBasedTableOptions table;
  table.block_cache = cache;
  options.table_factory.reset(rocksdb::NewBlockBasedTableFactory(table));
  switch (column) {
    case Column::kTiles:
    case Column::kBlobs:
      // Point blocks and deliverables are large values: keep them out of the LSM tree so
      // compaction does not rewrite them.
      options.enable_blob_files = true;
      options.min_blob_size = 16 << 10;
      options.enable_blob_garbage_collection = true;
      // Values move to blob files only when a memtable flushes, so the memtable holds them
      // whole until then: keep it small, so ingest memory stays flat in the survey size.
      options.write_buffer_size = 16 << 20;
      break;
    case Column::kQueue:
      // Every entry is deleted once its job finishes. Compact files dense with tombstones so
      // the restart scan of the unfinished jobs does not wade through them.
      options.table_properties_collector_factories.push_back(
          rocksdb::NewCompactOnDeletionCollectorFactory(/*sliding_window_size=*/1024,
                                                        /*deletion_trigger=*/512));
      break;
    default:
      break;
  }
  return options;
}

}  // namespace

absl::Status FromRocksStatus(const rocksdb::Status& status, absl::string_view what) {
  if (status.ok()) return absl::OkStatus();
  std::string message = absl::StrCat(what, ": ", status.ToString());
  if (status.IsNotFound()) return absl::NotFoundError(message);
  if (status.IsCorruption()) return absl::DataLossError(message);
  if (status.IsInvalidArgument()) return absl::InvalidArgumentError(message);
  if (status.IsIOError() && status.subcode() == rocksdb::Status::kNoSpace) {
    return absl::ResourceExhaustedError(message);
  }
  return absl::UnavailableError(message);
}

absl::StatusOr<std::unique_ptr<RocksDatabase>> RocksDatabase::Open(
    const std::string& path, const RocksDatabaseOptions& options) {
  rocksdb::DBOptions db_options;
  db_options.create_if_missing = true;
  db_options.create_missing_column_families = true;
  db_options.IncreaseParallelism(2);
  std::shared_ptr<rocksdb::Cache> cache = rocksdb::NewLRUCache(options.block_cache_bytes);

  std::vector<rocksdb::ColumnFamilyDescriptor> descriptors;
  descriptors.emplace_back(rocksdb::kDefaultColumnFamilyName, rocksdb::ColumnFamilyOptions());
  for (int i = 0; i < kColumnCount; ++i) {
    descriptors.emplace_back(kColumnNames[i], OptionsFor(static_cast<Column>(i), cache));
  }
  std::vector<rocksdb::ColumnFamilyHandle*> handles;
  rocksdb::DB* raw = nullptr;
  rocksdb::Status status = rocksdb::DB::Open(db_options, path, descriptors, &handles, &raw);
  if (!status.ok()) return FromRocksStatus(status, absl::StrCat("opening database ", path));

  std::unique_ptr<RocksDatabase> database(new RocksDatabase());
  database->db_.reset(raw);
  database->default_handle_ = handles[0];
  for (int i = 0; i < kColumnCount; ++i) database->handles_[i] = handles[i + 1];
  database->write_options_.sync = options.sync_writes;
  return database;
}

RocksDatabase::~RocksDatabase() {
  if (db_ == nullptr) return;
  for (rocksdb::ColumnFamilyHandle* handle : handles_) db_->DestroyColumnFamilyHandle(handle);
  db_->DestroyColumnFamilyHandle(default_handle_);
  db_->Close().PermitUncheckedError();
}

absl::Status RocksDatabase::Write(rocksdb::WriteBatch* batch) {
  return FromRocksStatus(db_->Write(write_options_, batch), "database write");
}

absl::StatusOr<std::optional<std::string>> RocksDatabase::Get(Column column,
                                                              absl::string_view key) {
  std::string value;
  rocksdb::Status status = db_->Get(rocksdb::ReadOptions(), handle(column),
                                    rocksdb::Slice(key.data(), key.size()), &value);
  if (status.IsNotFound()) return std::nullopt;
  if (!status.ok()) return FromRocksStatus(status, "database read");
  return value;
}

absl::Status RocksDatabase::Scan(Column column, absl::string_view begin, absl::string_view end,
                                 ScanVisitor visit) {
  rocksdb::ReadOptions read_options;
  // Scans are bulk reads (a tile's blocks, a survey's scans) that are not read again soon: kept
  // out of the block cache, they do not evict what point lookups use, and a pass over a large
  // survey does not leave the cache full.
  read_options.fill_cache = false;
  // Tile blocks carry checksums of their own, which SurveyReader verifies (with the blocks'
  // count against the survey's record): RocksDB's, in software CRC32 on this build, would read
  // every byte a second time.
  read_options.verify_checksums = column != Column::kTiles;
  rocksdb::Slice lower(begin.data(), begin.size());
  rocksdb::Slice upper(end.data(), end.size());
  read_options.iterate_lower_bound = &lower;
  if (!end.empty()) read_options.iterate_upper_bound = &upper;
  std::unique_ptr<rocksdb::Iterator> it(db_->NewIterator(read_options, handle(column)));
  for (it->Seek(lower); it->Valid(); it->Next()) {
    if (!visit(absl::string_view(it->key().data(), it->key().size()),
               absl::string_view(it->value().data(), it->value().size()))) {
      break;
    }
  }
  return FromRocksStatus(it->status(), "database scan");
}

Column RocksDatabase::ColumnOf(Family family) {
  switch (family) {
    case Family::kSurveys:
      return Column::kSurveys;
    case Family::kScans:
      return Column::kScans;
    case Family::kTiles:
      return Column::kTiles;
    case Family::kResults:
      return Column::kResults;
  }
  return Column::kSurveys;
}

}  // namespace scanforge
