#include "common/formats/partial_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace scanforge {

absl::StatusOr<std::unique_ptr<PartialFile>> PartialFile::Create(const std::string& path) {
  const std::string partial = path + ".partial";
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (file == nullptr) {
    return absl::InternalError(absl::StrCat("cannot create ", partial, ": ", std::strerror(errno)));
  }
  return std::unique_ptr<PartialFile>(new PartialFile(path, file));
}

PartialFile::~PartialFile() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  ::unlink(partial_.c_str());
}

absl::Status PartialFile::Error(absl::string_view what) const {
  return absl::InternalError(
      absl::StrCat("cannot ", what, " ", partial_, ": ", std::strerror(errno)));
}

absl::Status PartialFile::Write(absl::string_view bytes) {
  if (file_ == nullptr) return absl::FailedPreconditionError(absl::StrCat(path_, ": committed"));
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) return Error("write");
  return absl::OkStatus();
}

absl::Status PartialFile::WriteAt(uint64_t offset, absl::string_view bytes) {
  if (file_ == nullptr) return absl::FailedPreconditionError(absl::StrCat(path_, ": committed"));
  if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0 ||
      std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size() ||
      std::fseek(file_, 0, SEEK_END) != 0) {
    return Error("write");
  }
  return absl::OkStatus();
}

absl::Status PartialFile::Commit() {
  if (file_ == nullptr) return absl::FailedPreconditionError(absl::StrCat(path_, ": committed"));
  absl::Status status;
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) status = Error("flush");
  if (std::fclose(file_) != 0 && status.ok()) status = Error("close");
  file_ = nullptr;
  if (status.ok() && std::rename(partial_.c_str(), path_.c_str()) != 0) status = Error("rename");
  if (!status.ok()) ::unlink(partial_.c_str());
  return status;
}

}  // namespace scanforge
