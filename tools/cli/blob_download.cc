#include "tools/cli/blob_download.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/util/sha256.h"
#include "scanforge/v1/data.grpc.pb.h"

namespace scanforge::cli {
namespace {

absl::Status Errno(absl::string_view what, const std::string& path) {
  return absl::Status(absl::ErrnoToStatusCode(errno),
                      absl::StrCat("cannot ", what, " ", path, ": ", std::strerror(errno)));
}

// Streams the blob into `out`; returns its record after checking the bytes against it.
absl::StatusOr<v1::BlobInfo> Receive(const Connection& connection, const std::string& blob_id,
                                     FILE* out, const std::string& out_path) {
  std::unique_ptr<v1::DataService::Stub> stub = v1::DataService::NewStub(connection.channel());
  grpc::ClientContext context;
  connection.PrepareStream(&context);
  v1::DownloadRequest request;
  request.set_blob_id(blob_id);
  std::unique_ptr<grpc::ClientReader<v1::DownloadChunk>> reader = stub->Download(&context, request);
  v1::DownloadChunk chunk;
  v1::BlobInfo info;
  Sha256 hash;
  int64_t size = 0;
  absl::Status local;  // a failure on this side, which ends the call early
  while (local.ok() && reader->Read(&chunk)) {
    if (chunk.has_info()) info = chunk.info();
    hash.Update(chunk.data());
    size += static_cast<int64_t>(chunk.data().size());
    if (std::fwrite(chunk.data().data(), 1, chunk.data().size(), out) != chunk.data().size()) {
      local = Errno("write", out_path);
      context.TryCancel();
    }
  }
  const absl::Status status = connection.Check(reader->Finish());
  if (!local.ok()) return local;
  if (!status.ok()) return status;
  if (info.id().empty()) {
    return absl::DataLossError(absl::StrCat("blob ", blob_id, ": the download carried no record"));
  }
  if (size != info.size_bytes()) {
    return absl::DataLossError(absl::StrCat("blob ", blob_id, ": received ", size,
                                            " bytes, its record says ", info.size_bytes()));
  }
  if (const std::string digest = hash.FinishHex(); digest != info.sha256_hex()) {
    return absl::DataLossError(absl::StrCat("blob ", blob_id, ": received sha256 ", digest,
                                            ", its record says ", info.sha256_hex()));
  }
  return info;
}

}  // namespace

absl::StatusOr<v1::BlobInfo> DownloadBlob(const Connection& connection, const std::string& blob_id,
                                          const std::string& path) {
  const std::filesystem::path target(path);
  const std::string partial =
      (target.parent_path() / absl::StrCat(".", target.filename().string(), ".partial")).string();
  std::unique_ptr<FILE, int (*)(FILE*)> out(std::fopen(partial.c_str(), "wb"), &std::fclose);
  if (out == nullptr) return Errno("create", partial);
  absl::StatusOr<v1::BlobInfo> info = Receive(connection, blob_id, out.get(), partial);
  if (info.ok() && std::fclose(out.release()) != 0) info = Errno("write", partial);
  if (info.ok() && std::rename(partial.c_str(), path.c_str()) != 0) {
    info = Errno("rename to", path);
  }
  if (!info.ok()) std::remove(partial.c_str());
  return info;
}

}  // namespace scanforge::cli
