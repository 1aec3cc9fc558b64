#include "common/jobs/job_context.h"

#include <fstream>

#include "absl/strings/str_cat.h"
#include "common/store/proto_convert.h"
#include "common/util/media_type.h"

namespace scanforge {

void JobContext::SetProgress(absl::string_view stage, double fraction, absl::string_view message) {
  absl::MutexLock lock(&mu_);
  progress_.set_stage(std::string(stage));
  progress_.set_fraction(fraction);
  progress_.set_message(std::string(message));
}

v1::Progress JobContext::progress() const {
  absl::MutexLock lock(&mu_);
  return progress_;
}

absl::Status JobContext::CheckStop() const {
  switch (stop_.load()) {
    case StopReason::kNone:
      return absl::OkStatus();
    case StopReason::kCancelled:
      return absl::CancelledError("the job was cancelled");
    case StopReason::kLeaseLost:
      return absl::CancelledError("the job's lease was lost");
    case StopReason::kShutdown:
      return absl::CancelledError("the worker is shutting down");
  }
  return absl::OkStatus();
}

void JobContext::RequestStop(StopReason reason) {
  StopReason none = StopReason::kNone;
  stop_.compare_exchange_strong(none, reason);
}

absl::StatusOr<BlobInfo> JobContext::AddResult(absl::string_view name, absl::string_view media_type,
                                               absl::string_view data) {
  absl::StatusOr<BlobInfo> blob = store_->PutBlob(fence(), name, media_type, data);
  if (!blob.ok()) return blob.status();
  AddResultBlob(name, *blob);
  return blob;
}

absl::Status JobContext::AddResultFile(absl::string_view name, const std::string& path) {
  constexpr size_t kChunk = 1 << 20;
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::UnavailableError(absl::StrCat("cannot read deliverable ", path));
  absl::StatusOr<std::unique_ptr<BlobWriter>> writer =
      store_->NewBlobWriter(fence(), name, MediaTypeOf(std::string(name)));
  if (!writer.ok()) return writer.status();
  std::string chunk(kChunk, '\0');
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const std::streamsize got = in.gcount();
    if (got <= 0) break;
    if (absl::Status s = (*writer)->Append(absl::string_view(chunk.data(), got)); !s.ok()) return s;
    if (absl::Status s = CheckStop(); !s.ok()) return s;
  }
  if (in.bad()) return absl::UnavailableError(absl::StrCat("reading deliverable ", path));
  absl::StatusOr<BlobInfo> blob = (*writer)->Commit();
  if (!blob.ok()) return blob.status();
  AddResultBlob(name, *blob);
  return absl::OkStatus();
}

void JobContext::AddResultBlob(absl::string_view name, const BlobInfo& blob) {
  v1::ResultRef ref;
  ref.set_name(std::string(name));
  ref.set_blob_id(blob.id);
  ref.set_media_type(blob.media_type);
  ref.set_size_bytes(blob.size_bytes);
  results_.push_back(std::move(ref));
}

void JobContext::AddCommitWrite(const StoreWrite& write) {
  commit_writes_.push_back(ToProto(write));
}

void JobContext::SetErrorDetail(v1::ErrorDetail detail) { error_detail_ = std::move(detail); }

}  // namespace scanforge
