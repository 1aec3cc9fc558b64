#include "common/store/store.h"

namespace scanforge {

absl::StatusOr<BlobInfo> Store::PutBlob(const Fence& fence, absl::string_view name,
                                        absl::string_view media_type, absl::string_view data) {
  absl::StatusOr<std::unique_ptr<BlobWriter>> writer = NewBlobWriter(fence, name, media_type);
  if (!writer.ok()) return writer.status();
  if (absl::Status status = (*writer)->Append(data); !status.ok()) return status;
  return (*writer)->Commit();
}

absl::StatusOr<std::string> Store::ReadBlobToString(absl::string_view blob_id) {
  std::string out;
  absl::Status status = ReadBlob(blob_id, [&out](absl::string_view chunk) {
    out.append(chunk.data(), chunk.size());
    return absl::OkStatus();
  });
  if (!status.ok()) return status;
  return out;
}

std::string PrefixEnd(absl::string_view prefix) {
  std::string end(prefix);
  while (!end.empty()) {
    unsigned char last = static_cast<unsigned char>(end.back());
    if (last != 0xff) {
      end.back() = static_cast<char>(last + 1);
      return end;
    }
    end.pop_back();
  }
  return end;  // every byte was 0xff: no upper bound
}

}  // namespace scanforge
