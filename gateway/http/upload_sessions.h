#ifndef SCANFORGE_GATEWAY_HTTP_UPLOAD_SESSIONS_H_
#define SCANFORGE_GATEWAY_HTTP_UPLOAD_SESSIONS_H_

#include <memory>
#include <optional>
#include <string>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "common/store/blob_store.h"
#include "scanforge/v1/data.pb.h"

namespace scanforge::http {

struct UploadState {
  std::string upload_id;
  v1::UploadHeader header;
  int64_t received = 0;          // bytes stored, from the start of the file
  std::optional<BlobInfo> blob;  // once the last byte came and the digest matched
};

// The dashboard's uploads, sent in chunks over as many requests as the browser needs: each
// upload holds the same blob writer DataService.Upload uses (size, SHA-256 and the size limit
// checked as there), kept open between chunks. An upload cut off (a dropped connection, a
// closed tab) resumes: the browser asks which bytes the gateway has and sends the rest. Uploads
// live in memory: a gateway restart drops unfinished ones (their chunks are removed on open),
// and one left idle for `idle_limit` is dropped when the next one opens.
class UploadSessions {
 public:
  UploadSessions(BlobStore* blobs, int64_t max_upload_bytes,
                 absl::Duration idle_limit = absl::Hours(24))
      : blobs_(blobs), max_upload_bytes_(max_upload_bytes), idle_limit_(idle_limit) {}

  // A new upload of `header` (name, size, SHA-256, media type), or the unfinished one of the
  // same name, size and digest, so a browser that lost track of its upload finds it again.
  absl::StatusOr<UploadState> Open(const v1::UploadHeader& header);
  // NOT_FOUND for an unknown upload.
  absl::StatusOr<UploadState> State(const std::string& upload_id);
  // Stores `data` as the bytes from `offset` on. Bytes the upload already has are skipped (a
  // chunk resent after its reply was lost); FAILED_PRECONDITION naming the bytes received for
  // an offset past them. The last byte commits the blob, refused (and the upload ended) if its
  // digest differs from the declared one.
  absl::StatusOr<UploadState> Append(const std::string& upload_id, int64_t offset,
                                     absl::string_view data);

 private:
  struct Upload {
    absl::Mutex mu;
    UploadState state ABSL_GUARDED_BY(mu);
    std::unique_ptr<BlobWriter> writer ABSL_GUARDED_BY(mu);
    absl::Time last_used ABSL_GUARDED_BY(mu);
  };

  std::shared_ptr<Upload> Find(const std::string& upload_id);
  // `writer_failed`: the blob writer refused the bytes, and the upload is over.
  absl::StatusOr<UploadState> AppendLocked(Upload& upload, int64_t offset, absl::string_view data,
                                           bool* writer_failed);
  void Drop(const std::string& upload_id);

  BlobStore* const blobs_;
  const int64_t max_upload_bytes_;
  const absl::Duration idle_limit_;
  absl::Mutex mu_;
  absl::flat_hash_map<std::string, std::shared_ptr<Upload>> uploads_ ABSL_GUARDED_BY(mu_);
};

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_UPLOAD_SESSIONS_H_
