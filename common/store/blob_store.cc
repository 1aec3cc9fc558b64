#include "common/store/blob_store.h"

#include "absl/base/internal/endian.h"
#include "absl/strings/str_cat.h"
#include "common/store/proto_convert.h"
#include "common/util/ids.h"
#include "common/util/sha256.h"
#include "scanforge/v1/data.pb.h"

namespace scanforge {
namespace {

// Key layout inside the blobs column family.
std::string InfoKey(absl::string_view id) { return absl::StrCat("i/", id); }
std::string PendingKey(absl::string_view id) { return absl::StrCat("p/", id); }
std::string ChunkPrefix(absl::string_view id) { return absl::StrCat("c/", id, "/"); }
std::string ChunkKey(absl::string_view id, uint64_t index) {
  std::string key = ChunkPrefix(id);
  char be[8];
  absl::big_endian::Store64(be, index);
  key.append(be, sizeof(be));
  return key;
}

}  // namespace

class RocksBlobWriter : public BlobWriter {
 public:
  RocksBlobWriter(BlobStore* store, BlobInfo info, BlobExpectation expect)
      : store_(store), info_(std::move(info)), expect_(std::move(expect)) {}

  ~RocksBlobWriter() override {
    if (!committed_) store_->Discard(info_.id).IgnoreError();
  }

  absl::Status Append(absl::string_view data) override {
    if (!status_.ok()) return status_;
    if (info_.size_bytes + static_cast<int64_t>(data.size()) > expect_.max_bytes) {
      return status_ = absl::ResourceExhaustedError(absl::StrCat("blob '", info_.name,
                                                                 "' exceeds the size limit of ",
                                                                 expect_.max_bytes, " bytes"));
    }
    if (expect_.size_bytes >= 0 &&
        info_.size_bytes + static_cast<int64_t>(data.size()) > expect_.size_bytes) {
      return status_ = absl::InvalidArgumentError(
                 absl::StrCat("blob '", info_.name, "' is longer than its declared size of ",
                              expect_.size_bytes, " bytes"));
    }
    hash_.Update(data);
    info_.size_bytes += static_cast<int64_t>(data.size());
    while (!data.empty()) {
      size_t take = std::min(data.size(), BlobStore::kChunkBytes - buffer_.size());
      buffer_.append(data.data(), take);
      data.remove_prefix(take);
      if (buffer_.size() == BlobStore::kChunkBytes) {
        if (absl::Status s = Flush(); !s.ok()) return status_ = s;
      }
    }
    return absl::OkStatus();
  }

  absl::StatusOr<BlobInfo> Commit() override {
    if (!status_.ok()) return status_;
    if (committed_) return absl::FailedPreconditionError("blob already committed");
    if (absl::Status s = Flush(); !s.ok()) return status_ = s;
    if (expect_.size_bytes >= 0 && info_.size_bytes != expect_.size_bytes) {
      return status_ = absl::InvalidArgumentError(
                 absl::StrCat("blob '", info_.name, "' is ", info_.size_bytes,
                              " bytes, its header declared ", expect_.size_bytes));
    }
    info_.sha256_hex = hash_.FinishHex();
    if (!expect_.sha256_hex.empty() && info_.sha256_hex != expect_.sha256_hex) {
      return status_ = absl::DataLossError(absl::StrCat("blob '", info_.name, "' has sha256 ",
                                                        info_.sha256_hex, ", its header declared ",
                                                        expect_.sha256_hex));
    }
    rocksdb::WriteBatch batch;
    RocksDatabase* db = store_->database_;
    batch.Put(db->handle(Column::kBlobs), InfoKey(info_.id), ToProto(info_).SerializeAsString());
    batch.Delete(db->handle(Column::kBlobs), PendingKey(info_.id));
    if (absl::Status s = db->Write(&batch); !s.ok()) return status_ = s;
    committed_ = true;
    return info_;
  }

 private:
  absl::Status Flush() {
    if (buffer_.empty()) return absl::OkStatus();
    RocksDatabase* db = store_->database_;
    rocksdb::WriteBatch batch;
    batch.Put(db->handle(Column::kBlobs), ChunkKey(info_.id, next_chunk_++), buffer_);
    buffer_.clear();
    return db->Write(&batch);
  }

  BlobStore* store_;
  BlobInfo info_;
  BlobExpectation expect_;
  Sha256 hash_;
  std::string buffer_;
  uint64_t next_chunk_ = 0;
  bool committed_ = false;
  absl::Status status_;
};

absl::StatusOr<std::unique_ptr<BlobWriter>> BlobStore::NewWriter(absl::string_view name,
                                                                 absl::string_view media_type,
                                                                 const BlobExpectation& expect) {
  if (expect.size_bytes > expect.max_bytes) {
    return absl::ResourceExhaustedError(absl::StrCat("blob '", name, "' of ", expect.size_bytes,
                                                     " bytes exceeds the size limit of ",
                                                     expect.max_bytes, " bytes"));
  }
  BlobInfo info;
  info.created_ms = clock_->NowMs();
  info.id = NewSortableId("b", info.created_ms);
  info.name = std::string(name);
  info.media_type = std::string(media_type);
  info.job_id = expect.job_id;
  rocksdb::WriteBatch batch;
  batch.Put(database_->handle(Column::kBlobs), PendingKey(info.id), "");
  if (absl::Status s = database_->Write(&batch); !s.ok()) return s;
  return std::make_unique<RocksBlobWriter>(this, std::move(info), expect);
}

absl::Status BlobStore::Discard(const std::string& blob_id) {
  rocksdb::WriteBatch batch;
  std::string begin = ChunkPrefix(blob_id);
  batch.DeleteRange(database_->handle(Column::kBlobs), begin, PrefixEnd(begin));
  batch.Delete(database_->handle(Column::kBlobs), PendingKey(blob_id));
  return database_->Write(&batch);
}

absl::Status BlobStore::RemoveIncomplete() {
  std::vector<std::string> pending;
  absl::Status status = database_->Scan(Column::kBlobs, "p/", PrefixEnd("p/"),
                                        [&pending](absl::string_view key, absl::string_view) {
                                          pending.emplace_back(key.substr(2));
                                          return true;
                                        });
  if (!status.ok()) return status;
  for (const std::string& id : pending) {
    if (absl::Status s = Discard(id); !s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::StatusOr<BlobInfo> BlobStore::Info(absl::string_view blob_id) {
  absl::StatusOr<std::optional<std::string>> value =
      database_->Get(Column::kBlobs, InfoKey(blob_id));
  if (!value.ok()) return value.status();
  if (!value->has_value()) return absl::NotFoundError(absl::StrCat("no blob ", blob_id));
  v1::BlobInfo proto;
  if (!proto.ParseFromString(**value)) {
    return absl::DataLossError(absl::StrCat("blob ", blob_id, ": corrupt info record"));
  }
  return FromProto(proto);
}

absl::Status BlobStore::Read(absl::string_view blob_id, ChunkVisitor visit) {
  absl::StatusOr<BlobInfo> info = Info(blob_id);
  if (!info.ok()) return info.status();
  int64_t seen = 0;
  absl::Status visit_status;
  std::string begin = ChunkPrefix(blob_id);
  absl::Status status = database_->Scan(Column::kBlobs, begin, PrefixEnd(begin),
                                        [&](absl::string_view, absl::string_view chunk) {
                                          seen += static_cast<int64_t>(chunk.size());
                                          visit_status = visit(chunk);
                                          return visit_status.ok();
                                        });
  if (!status.ok()) return status;
  if (!visit_status.ok()) return visit_status;
  if (seen != info->size_bytes) {
    return absl::DataLossError(absl::StrCat("blob ", blob_id, ": stored chunks hold ", seen,
                                            " bytes, its record says ", info->size_bytes));
  }
  return absl::OkStatus();
}

absl::Status BlobStore::List(absl::string_view page_token, int page_size,
                             std::vector<BlobInfo>* blobs, std::string* next_page_token) {
  std::string begin = page_token.empty() ? "i/" : absl::StrCat(InfoKey(page_token), "\x01");
  absl::Status parse_status;
  next_page_token->clear();
  absl::Status status = database_->Scan(
      Column::kBlobs, begin, PrefixEnd("i/"), [&](absl::string_view, absl::string_view value) {
        v1::BlobInfo proto;
        if (!proto.ParseFromArray(value.data(), static_cast<int>(value.size()))) {
          parse_status = absl::DataLossError("corrupt blob info record");
          return false;
        }
        if (static_cast<int>(blobs->size()) == page_size) {
          *next_page_token = blobs->back().id;
          return false;
        }
        blobs->push_back(FromProto(proto));
        return true;
      });
  if (!status.ok()) return status;
  return parse_status;
}

}  // namespace scanforge
