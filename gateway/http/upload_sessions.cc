#include "gateway/http/upload_sessions.h"

#include <vector>

#include "absl/strings/str_cat.h"
#include "common/util/ids.h"
#include "gateway/data_service.h"
#include "spdlog/spdlog.h"

namespace scanforge::http {

absl::StatusOr<UploadState> UploadSessions::Open(const v1::UploadHeader& header) {
  const absl::Time now = absl::Now();
  std::vector<std::shared_ptr<Upload>> idle;
  {
    absl::MutexLock lock(&mu_);
    for (auto it = uploads_.begin(); it != uploads_.end();) {
      std::shared_ptr<Upload> upload = it->second;
      absl::MutexLock upload_lock(&upload->mu);
      const v1::UploadHeader& open = upload->state.header;
      if (open.name() == header.name() && open.size_bytes() == header.size_bytes() &&
          open.sha256_hex() == header.sha256_hex() && !upload->state.blob.has_value()) {
        upload->last_used = now;
        return upload->state;
      }
      if (now - upload->last_used > idle_limit_) {
        idle.push_back(upload);  // its writer discards the chunks once the last reference goes
        uploads_.erase(it++);
      } else {
        ++it;
      }
    }
  }
  absl::StatusOr<std::unique_ptr<BlobWriter>> writer =
      NewUploadWriter(blobs_, header, max_upload_bytes_);
  if (!writer.ok()) return writer.status();
  auto upload = std::make_shared<Upload>();
  UploadState state;
  {
    absl::MutexLock upload_lock(&upload->mu);
    upload->state.upload_id = NewSortableId("u", absl::ToUnixMillis(now));
    upload->state.header = header;
    upload->writer = *std::move(writer);
    upload->last_used = now;
    state = upload->state;
  }
  // The table's lock is never taken while holding an upload's (Open takes them the other way).
  absl::MutexLock lock(&mu_);
  uploads_[state.upload_id] = upload;
  return state;
}

std::shared_ptr<UploadSessions::Upload> UploadSessions::Find(const std::string& upload_id) {
  absl::MutexLock lock(&mu_);
  auto it = uploads_.find(upload_id);
  return it == uploads_.end() ? nullptr : it->second;
}

void UploadSessions::Drop(const std::string& upload_id) {
  absl::MutexLock lock(&mu_);
  uploads_.erase(upload_id);
}

absl::StatusOr<UploadState> UploadSessions::State(const std::string& upload_id) {
  std::shared_ptr<Upload> upload = Find(upload_id);
  if (upload == nullptr) return absl::NotFoundError(absl::StrCat("no upload ", upload_id));
  absl::MutexLock lock(&upload->mu);
  return upload->state;
}

absl::StatusOr<UploadState> UploadSessions::Append(const std::string& upload_id, int64_t offset,
                                                   absl::string_view data) {
  std::shared_ptr<Upload> upload = Find(upload_id);
  if (upload == nullptr) return absl::NotFoundError(absl::StrCat("no upload ", upload_id));
  bool writer_failed = false;
  absl::StatusOr<UploadState> result = AppendLocked(*upload, offset, data, &writer_failed);
  // A writer that failed is done for: the upload starts again. Dropped here, outside the
  // upload's lock, since Open takes the table's lock before an upload's.
  if (writer_failed) Drop(upload_id);
  return result;
}

absl::StatusOr<UploadState> UploadSessions::AppendLocked(Upload& upload, int64_t offset,
                                                         absl::string_view data,
                                                         bool* writer_failed) {
  absl::MutexLock lock(&upload.mu);
  UploadState& state = upload.state;
  upload.last_used = absl::Now();
  if (state.blob.has_value()) return state;
  if (offset < 0 || offset > state.received) {
    return absl::FailedPreconditionError(absl::StrCat("offset: upload ", state.upload_id, " has ",
                                                      state.received, " bytes; send from there"));
  }
  const int64_t known = state.received - offset;
  if (known > static_cast<int64_t>(data.size())) return state;
  data.remove_prefix(static_cast<size_t>(known));
  if (!data.empty()) {
    if (absl::Status s = upload.writer->Append(data); !s.ok()) {
      *writer_failed = true;
      return s;
    }
    state.received += static_cast<int64_t>(data.size());
  }
  if (state.received < state.header.size_bytes()) return state;
  absl::StatusOr<BlobInfo> blob = upload.writer->Commit();
  if (!blob.ok()) {
    *writer_failed = true;
    return blob.status();
  }
  spdlog::info("stored blob {} '{}' ({} bytes, dashboard upload {})", blob->id, blob->name,
               blob->size_bytes, state.upload_id);
  state.blob = *std::move(blob);
  return state;
}

}  // namespace scanforge::http
