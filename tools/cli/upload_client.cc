#include "tools/cli/upload_client.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>

#include "absl/functional/function_ref.h"
#include "absl/strings/str_cat.h"
#include "common/cli/terminal.h"
#include "common/util/media_type.h"
#include "common/util/sha256.h"
#include "scanforge/v1/data.grpc.pb.h"

namespace scanforge::cli {
namespace {

constexpr size_t kChunkBytes = 1 << 20;

// Feeds the file to `consume` in chunks of kChunkBytes until the end or until `consume` returns
// false. Errors are about reading the file only.
absl::Status ReadChunks(const std::string& path,
                        absl::FunctionRef<bool(absl::string_view)> consume) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (file == nullptr) {
    return absl::Status(absl::ErrnoToStatusCode(errno),
                        absl::StrCat("cannot open ", path, ": ", std::strerror(errno)));
  }
  std::string buffer(kChunkBytes, '\0');
  while (true) {
    const size_t n = std::fread(buffer.data(), 1, buffer.size(), file.get());
    if (n > 0 && !consume(absl::string_view(buffer.data(), n))) return absl::OkStatus();
    if (n < buffer.size()) break;
  }
  if (std::ferror(file.get())) {
    return absl::Status(absl::ErrnoToStatusCode(errno),
                        absl::StrCat("cannot read ", path, ": ", std::strerror(errno)));
  }
  return absl::OkStatus();
}

// A progress line on stderr, redrawn whenever the whole percentage changes.
class UploadProgress {
 public:
  UploadProgress(std::string name, int64_t total) : name_(std::move(name)), total_(total) {}

  void Add(int64_t bytes) {
    done_ += bytes;
    const int percent = total_ > 0 ? static_cast<int>(done_ * 100 / total_) : 100;
    if (percent == percent_) return;
    percent_ = percent;
    std::fprintf(stderr, "%s%s %s %3d%%", kClearLine, name_.c_str(),
                 ProgressBar(percent / 100.0, 30).c_str(), percent);
  }
  void End() const {
    if (percent_ >= 0) std::fprintf(stderr, "%s", kClearLine);
  }

 private:
  const std::string name_;
  const int64_t total_;
  int64_t done_ = 0;
  int percent_ = -1;
};

absl::StatusOr<v1::UploadHeader> DescribeFile(const std::string& path, const std::string& name,
                                              const std::string& media_type) {
  v1::UploadHeader header;
  header.set_name(name);
  header.set_media_type(media_type.empty() ? MediaTypeOf(path) : media_type);
  Sha256 hash;
  int64_t size = 0;
  absl::Status read = ReadChunks(path, [&](absl::string_view chunk) {
    hash.Update(chunk);
    size += static_cast<int64_t>(chunk.size());
    return true;
  });
  if (!read.ok()) return read;
  header.set_size_bytes(size);
  header.set_sha256_hex(hash.FinishHex());
  return header;
}

}  // namespace

absl::StatusOr<v1::BlobInfo> UploadFile(const Connection& connection, const std::string& path,
                                        const std::string& name, const std::string& media_type) {
  absl::StatusOr<v1::UploadHeader> header = DescribeFile(path, name, media_type);
  if (!header.ok()) return header.status();

  std::unique_ptr<v1::DataService::Stub> stub = v1::DataService::NewStub(connection.channel());
  grpc::ClientContext context;
  connection.PrepareStream(&context);
  v1::BlobInfo info;
  std::unique_ptr<grpc::ClientWriter<v1::UploadRequest>> writer = stub->Upload(&context, &info);
  v1::UploadRequest request;
  *request.mutable_header() = *header;
  // A failed Write means the gateway ended the call; Finish says why.
  bool open = writer->Write(request);
  std::optional<UploadProgress> progress;
  if (IsTty(stderr)) progress.emplace(path, header->size_bytes());
  absl::Status read = absl::OkStatus();
  if (open) {
    read = ReadChunks(path, [&](absl::string_view chunk) {
      request.set_chunk(chunk.data(), chunk.size());
      open = writer->Write(request);
      if (progress.has_value()) progress->Add(static_cast<int64_t>(chunk.size()));
      return open;
    });
  }
  if (progress.has_value()) progress->End();
  if (!read.ok()) {
    // Abandon the call rather than commit: the gateway would refuse the short blob anyway.
    context.TryCancel();
    writer->Finish();
    return read;
  }
  if (open) writer->WritesDone();
  if (absl::Status status = connection.Check(writer->Finish()); !status.ok()) {
    return absl::Status(status.code(), absl::StrCat(path, ": ", status.message()));
  }
  return info;
}

}  // namespace scanforge::cli
