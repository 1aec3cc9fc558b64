#include "tools/simulate/binary_file.h"

#include <bit>
#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace scanforge::simulate {

static_assert(std::endian::native == std::endian::little,
              "the simulator's binary formats are little-endian and written in host order");

namespace {

constexpr size_t kBufferBytes = 1 << 20;

}  // namespace

absl::StatusOr<std::unique_ptr<BinaryFile>> BinaryFile::Create(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot create ", path, ": ", std::strerror(errno)));
  }
  std::setvbuf(file, nullptr, _IOFBF, kBufferBytes);
  return std::unique_ptr<BinaryFile>(new BinaryFile(path, file));
}

BinaryFile::~BinaryFile() {
  if (file_ != nullptr) std::fclose(file_);
}

absl::Status BinaryFile::Error(const char* action) const {
  return absl::InternalError(absl::StrCat(action, " ", path_, ": ", std::strerror(errno)));
}

absl::Status BinaryFile::Write(const void* data, size_t size) {
  if (size > 0 && std::fwrite(data, 1, size, file_) != size) return Error("cannot write");
  return absl::OkStatus();
}

absl::Status BinaryFile::Patch(uint64_t offset, const void* data, size_t size) {
  if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0) return Error("cannot seek in");
  if (absl::Status status = Write(data, size); !status.ok()) return status;
  if (std::fseek(file_, 0, SEEK_END) != 0) return Error("cannot seek in");
  return absl::OkStatus();
}

absl::Status BinaryFile::Close() {
  std::FILE* file = file_;
  file_ = nullptr;
  if (std::fclose(file) != 0) return Error("cannot close");
  return absl::OkStatus();
}

}  // namespace scanforge::simulate
