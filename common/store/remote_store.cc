#include "common/store/remote_store.h"

#include "absl/strings/str_cat.h"
#include "common/rpc/status.h"
#include "common/store/blob_store.h"
#include "common/store/proto_convert.h"

namespace scanforge {
namespace {

class RemoteBlobWriter : public BlobWriter {
 public:
  RemoteBlobWriter(const GatewayChannel& channel, v1::DataService::Stub* stub,
                   v1::UploadHeader header)
      : header_(std::move(header)) {
    channel.Prepare(&context_);
    stream_ = stub->Upload(&context_, &info_);
    v1::UploadRequest request;
    *request.mutable_header() = header_;
    if (!stream_->Write(request)) broken_ = true;
  }

  ~RemoteBlobWriter() override {
    // An uncommitted upload is abandoned; the gateway discards what it received.
    if (!done_) context_.TryCancel();
  }

  absl::Status Append(absl::string_view data) override {
    while (!data.empty() && !broken_) {
      size_t take = std::min(data.size(), BlobStore::kChunkBytes);
      v1::UploadRequest request;
      request.set_chunk(std::string(data.substr(0, take)));
      data.remove_prefix(take);
      if (!stream_->Write(request)) broken_ = true;
    }
    if (broken_) return Finish().status();
    return absl::OkStatus();
  }

  absl::StatusOr<BlobInfo> Commit() override { return Finish(); }

 private:
  absl::StatusOr<BlobInfo> Finish() {
    if (!done_) {
      stream_->WritesDone();
      status_ = FromGrpcStatus(stream_->Finish());
      done_ = true;
    }
    if (!status_.ok()) {
      return absl::Status(status_.code(),
                          absl::StrCat("uploading ", header_.name(), ": ", status_.message()));
    }
    return FromProto(info_);
  }

  v1::UploadHeader header_;
  grpc::ClientContext context_;
  v1::BlobInfo info_;
  std::unique_ptr<grpc::ClientWriter<v1::UploadRequest>> stream_;
  bool broken_ = false;
  bool done_ = false;
  absl::Status status_;
};

}  // namespace

RemoteStore::RemoteStore(GatewayChannel channel)
    : channel_(std::move(channel)),
      store_(v1::StoreService::NewStub(channel_.channel())),
      data_(v1::DataService::NewStub(channel_.channel())) {}

absl::StatusOr<std::optional<std::string>> RemoteStore::Get(Family family, absl::string_view key) {
  grpc::ClientContext context;
  channel_.Prepare(&context);
  v1::StoreGetRequest request;
  request.set_family(ToProto(family));
  request.set_key(std::string(key));
  v1::StoreGetResponse response;
  absl::Status status = FromGrpcStatus(store_->Get(&context, request, &response));
  if (!status.ok()) return status;
  if (!response.found()) return std::nullopt;
  return std::move(*response.mutable_value());
}

absl::Status RemoteStore::Scan(Family family, absl::string_view begin, absl::string_view end,
                               ScanVisitor visit) {
  grpc::ClientContext context;
  channel_.Prepare(&context);
  v1::StoreScanRequest request;
  request.set_family(ToProto(family));
  request.set_begin(std::string(begin));
  request.set_end(std::string(end));
  std::unique_ptr<grpc::ClientReader<v1::StoreScanResponse>> reader =
      store_->Scan(&context, request);
  v1::StoreScanResponse response;
  bool stopped = false;
  while (!stopped && reader->Read(&response)) {
    for (const v1::StoreEntry& entry : response.entries()) {
      if (!visit(entry.key(), entry.value())) {
        stopped = true;
        break;
      }
    }
  }
  if (stopped) {
    context.TryCancel();
    reader->Finish().ok();
    return absl::OkStatus();
  }
  return FromGrpcStatus(reader->Finish());
}

absl::Status RemoteStore::Write(const Fence& fence, absl::Span<const StoreWrite> writes) {
  grpc::ClientContext context;
  channel_.Prepare(&context);
  v1::StoreWriteRequest request;
  request.set_job_id(fence.job_id);
  request.set_lease_epoch(fence.epoch);
  for (const StoreWrite& write : writes) *request.add_writes() = ToProto(write);
  v1::StoreWriteResponse response;
  return FromGrpcStatus(store_->Write(&context, request, &response));
}

absl::StatusOr<std::unique_ptr<BlobWriter>> RemoteStore::NewBlobWriter(
    const Fence& fence, absl::string_view name, absl::string_view media_type) {
  v1::UploadHeader header;
  header.set_name(std::string(name));
  header.set_media_type(std::string(media_type));
  header.set_job_id(fence.job_id);
  header.set_lease_epoch(fence.epoch);
  return std::make_unique<RemoteBlobWriter>(channel_, data_.get(), std::move(header));
}

absl::StatusOr<BlobInfo> RemoteStore::GetBlobInfo(absl::string_view blob_id) {
  grpc::ClientContext context;
  channel_.Prepare(&context);
  v1::DownloadRequest request;
  request.set_blob_id(std::string(blob_id));
  v1::BlobInfo info;
  absl::Status status = FromGrpcStatus(data_->GetBlobInfo(&context, request, &info));
  if (!status.ok()) return status;
  return FromProto(info);
}

absl::Status RemoteStore::ReadBlob(absl::string_view blob_id, ChunkVisitor visit) {
  grpc::ClientContext context;
  channel_.Prepare(&context);
  v1::DownloadRequest request;
  request.set_blob_id(std::string(blob_id));
  std::unique_ptr<grpc::ClientReader<v1::DownloadChunk>> reader =
      data_->Download(&context, request);
  v1::DownloadChunk chunk;
  absl::Status visit_status;
  while (visit_status.ok() && reader->Read(&chunk)) {
    if (!chunk.data().empty()) visit_status = visit(chunk.data());
  }
  if (!visit_status.ok()) {
    context.TryCancel();
    reader->Finish().ok();
    return visit_status;
  }
  return FromGrpcStatus(reader->Finish());
}

}  // namespace scanforge
