#include "common/store/local_store.h"

namespace scanforge {
namespace {

// Commits the wrapped writer only while its lease is current.
class FencedBlobWriter : public BlobWriter {
 public:
  FencedBlobWriter(LocalStore* store, Fence fence, std::unique_ptr<BlobWriter> inner)
      : store_(store), fence_(std::move(fence)), inner_(std::move(inner)) {}

  absl::Status Append(absl::string_view data) override { return inner_->Append(data); }

  absl::StatusOr<BlobInfo> Commit() override {
    absl::StatusOr<BlobInfo> info;
    absl::Status status = store_->Fenced(fence_, [&] {
      info = inner_->Commit();
      return info.status();
    });
    if (!status.ok()) return status;
    return info;
  }

 private:
  LocalStore* store_;
  Fence fence_;
  std::unique_ptr<BlobWriter> inner_;
};

}  // namespace

absl::Status LocalStore::Fenced(const Fence& fence, absl::FunctionRef<absl::Status()> write) {
  if (gate_ == nullptr) return write();
  if (fence.job_id.empty()) {
    return absl::PermissionDeniedError("writes to a served store must name the job's lease");
  }
  return gate_->WithFence(fence, write);
}

absl::StatusOr<std::optional<std::string>> LocalStore::Get(Family family, absl::string_view key) {
  return database_->Get(RocksDatabase::ColumnOf(family), key);
}

absl::Status LocalStore::Scan(Family family, absl::string_view begin, absl::string_view end,
                              ScanVisitor visit) {
  return database_->Scan(RocksDatabase::ColumnOf(family), begin, end, visit);
}

absl::Status LocalStore::Write(const Fence& fence, absl::Span<const StoreWrite> writes) {
  rocksdb::WriteBatch batch;
  for (const StoreWrite& write : writes) {
    rocksdb::ColumnFamilyHandle* handle = database_->handle(RocksDatabase::ColumnOf(write.family));
    if (write.erase) {
      batch.Delete(handle, write.key);
    } else {
      batch.Put(handle, write.key, write.value);
    }
  }
  return Fenced(fence, [&] { return database_->Write(&batch); });
}

absl::StatusOr<std::unique_ptr<BlobWriter>> LocalStore::NewBlobWriter(
    const Fence& fence, absl::string_view name, absl::string_view media_type) {
  // Checked now as well as at commit, so a stale worker learns before writing gigabytes.
  absl::Status status = Fenced(fence, [] { return absl::OkStatus(); });
  if (!status.ok()) return status;
  BlobExpectation expect;
  expect.job_id = fence.job_id;
  absl::StatusOr<std::unique_ptr<BlobWriter>> inner = blobs_->NewWriter(name, media_type, expect);
  if (!inner.ok()) return inner.status();
  return std::make_unique<FencedBlobWriter>(this, fence, *std::move(inner));
}

absl::StatusOr<BlobInfo> LocalStore::GetBlobInfo(absl::string_view blob_id) {
  return blobs_->Info(blob_id);
}

absl::Status LocalStore::ReadBlob(absl::string_view blob_id, ChunkVisitor visit) {
  return blobs_->Read(blob_id, visit);
}

}  // namespace scanforge
