#include "gateway/data_service.h"

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "common/rpc/status.h"
#include "common/store/proto_convert.h"
#include "spdlog/spdlog.h"

namespace scanforge {
namespace {

bool IsSha256Hex(absl::string_view hex) {
  if (hex.size() != 64) return false;
  for (char c : hex) {
    if (!absl::ascii_isxdigit(c) || absl::ascii_isupper(c)) return false;
  }
  return true;
}

}  // namespace

absl::StatusOr<std::unique_ptr<BlobWriter>> NewUploadWriter(BlobStore* blobs,
                                                            const v1::UploadHeader& header,
                                                            int64_t max_upload_bytes) {
  if (header.name().empty()) return absl::InvalidArgumentError("header.name: required");
  if (!IsSha256Hex(header.sha256_hex())) {
    return absl::InvalidArgumentError("header.sha256_hex: 64 lower-case hex digits required");
  }
  if (header.size_bytes() < 0) return absl::InvalidArgumentError("header.size_bytes: negative");
  BlobExpectation expect;
  expect.size_bytes = header.size_bytes();
  expect.sha256_hex = header.sha256_hex();
  expect.max_bytes = max_upload_bytes;
  return blobs->NewWriter(header.name(), header.media_type(), expect);
}

absl::StatusOr<std::unique_ptr<BlobWriter>> DataServiceImpl::OpenWriter(
    grpc::ServerContext* context, const v1::UploadHeader& header) {
  if (header.name().empty()) return absl::InvalidArgumentError("header.name: required");
  if (!header.job_id().empty()) {
    if (absl::Status s = auth_->Check(context, Role::kWorker); !s.ok()) return s;
    return store_->NewBlobWriter(Fence{header.job_id(), header.lease_epoch()}, header.name(),
                                 header.media_type());
  }
  if (absl::Status s = auth_->Check(context, Role::kOperator); !s.ok()) return s;
  return NewUploadWriter(blobs_, header, max_upload_bytes_);
}

grpc::Status DataServiceImpl::Upload(grpc::ServerContext* context,
                                     grpc::ServerReader<v1::UploadRequest>* reader,
                                     v1::BlobInfo* response) {
  v1::UploadRequest request;
  if (!reader->Read(&request) || !request.has_header()) {
    return ToGrpcStatus(absl::InvalidArgumentError("the first upload message must be a header"));
  }
  const v1::UploadHeader header = request.header();
  absl::StatusOr<std::unique_ptr<BlobWriter>> writer = OpenWriter(context, header);
  if (!writer.ok()) return ToGrpcStatus(writer.status());
  int64_t offset = 0;
  while (reader->Read(&request)) {
    if (request.has_header()) {
      return ToGrpcStatus(absl::InvalidArgumentError(
          absl::StrCat("upload of ", header.name(), ": a second header at byte ", offset)));
    }
    if (absl::Status s = (*writer)->Append(request.chunk()); !s.ok()) return ToGrpcStatus(s);
    offset += static_cast<int64_t>(request.chunk().size());
  }
  if (context->IsCancelled()) {
    return ToGrpcStatus(absl::CancelledError(
        absl::StrCat("upload of ", header.name(), " abandoned at byte ", offset)));
  }
  absl::StatusOr<BlobInfo> info = (*writer)->Commit();
  if (!info.ok()) return ToGrpcStatus(info.status());
  spdlog::info("stored blob {} '{}' ({} bytes){}", info->id, info->name, info->size_bytes,
               info->job_id.empty() ? "" : absl::StrCat(" for job ", info->job_id));
  *response = ToProto(*info);
  return grpc::Status::OK;
}

grpc::Status DataServiceImpl::Download(grpc::ServerContext* context,
                                       const v1::DownloadRequest* request,
                                       grpc::ServerWriter<v1::DownloadChunk>* writer) {
  if (absl::Status s = auth_->Check(context, Role::kViewer); !s.ok()) return ToGrpcStatus(s);
  absl::StatusOr<BlobInfo> info = blobs_->Info(request->blob_id());
  if (!info.ok()) return ToGrpcStatus(info.status());
  v1::DownloadChunk first;
  *first.mutable_info() = ToProto(*info);
  if (!writer->Write(first)) return grpc::Status::OK;
  absl::Status status = blobs_->Read(request->blob_id(), [&](absl::string_view chunk) {
    v1::DownloadChunk message;
    message.set_data(std::string(chunk));
    if (!writer->Write(message)) return absl::CancelledError("the client went away");
    return absl::OkStatus();
  });
  return ToGrpcStatus(status);
}

grpc::Status DataServiceImpl::GetBlobInfo(grpc::ServerContext* context,
                                          const v1::DownloadRequest* request,
                                          v1::BlobInfo* response) {
  if (absl::Status s = auth_->Check(context, Role::kViewer); !s.ok()) return ToGrpcStatus(s);
  absl::StatusOr<BlobInfo> info = blobs_->Info(request->blob_id());
  if (!info.ok()) return ToGrpcStatus(info.status());
  *response = ToProto(*info);
  return grpc::Status::OK;
}

grpc::Status DataServiceImpl::ListBlobs(grpc::ServerContext* context,
                                        const v1::ListBlobsRequest* request,
                                        v1::ListBlobsResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kViewer); !s.ok()) return ToGrpcStatus(s);
  if (request->page_size() < 0 || request->page_size() > 1000) {
    return ToGrpcStatus(absl::InvalidArgumentError("page_size: must be 0 to 1000"));
  }
  std::vector<BlobInfo> blobs;
  std::string next;
  absl::Status status = blobs_->List(
      request->page_token(), request->page_size() == 0 ? 100 : request->page_size(), &blobs, &next);
  if (!status.ok()) return ToGrpcStatus(status);
  for (const BlobInfo& info : blobs) *response->add_blobs() = ToProto(info);
  response->set_next_page_token(next);
  return grpc::Status::OK;
}

grpc::Status DataServiceImpl::ListResults(grpc::ServerContext* context,
                                          const v1::ListResultsRequest* request,
                                          v1::ListResultsResponse* response) {
  if (absl::Status s = auth_->Check(context, Role::kViewer); !s.ok()) return ToGrpcStatus(s);
  if (request->survey_id().empty()) {
    return ToGrpcStatus(absl::InvalidArgumentError("survey_id: required"));
  }
  const std::string prefix = absl::StrCat("s/", request->survey_id(), "/");
  absl::Status parse_status;
  absl::Status status = database_->Scan(
      Column::kResults, prefix, PrefixEnd(prefix), [&](absl::string_view, absl::string_view value) {
        if (!response->add_results()->ParseFromArray(value.data(),
                                                     static_cast<int>(value.size()))) {
          parse_status = absl::DataLossError("corrupt result record");
          return false;
        }
        return true;
      });
  if (!status.ok()) return ToGrpcStatus(status);
  return ToGrpcStatus(parse_status);
}

}  // namespace scanforge
