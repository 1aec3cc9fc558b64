#include "services/ground/fill/byte_grid_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

absl::Status IoError(const std::string& path, absl::string_view what, int64_t offset) {
  return absl::UnavailableError(
      absl::StrCat(path, ": ", what, " at byte offset ", offset, ": ", std::strerror(errno)));
}

}  // namespace

absl::StatusOr<std::unique_ptr<ByteGridFile>> ByteGridFile::Create(const std::string& path,
                                                                   const GridFrame& frame) {
  if (frame.width < 0 || frame.height < 0) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": negative grid size"));
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return IoError(path, "open", 0);
  std::unique_ptr<ByteGridFile> file(new ByteGridFile(path, frame, fd));
  // A file extended by truncation reads as zeros: every cell no data without writing it.
  if (::ftruncate(fd, frame.cells()) != 0) return IoError(path, "truncate", frame.cells());
  return file;
}

ByteGridFile::~ByteGridFile() { ::close(fd_); }

absl::Status ByteGridFile::Read(int col0, int row0, int cols, int rows, uint8_t* out) const {
  std::fill(out, out + static_cast<size_t>(cols) * rows, 0);
  const int c0 = std::max(col0, 0), c1 = std::min(col0 + cols, frame_.width);
  if (c0 >= c1) return absl::OkStatus();
  const size_t bytes = static_cast<size_t>(c1 - c0);
  for (int r = std::max(row0, 0); r < std::min(row0 + rows, frame_.height); ++r) {
    const int64_t offset = static_cast<int64_t>(r) * frame_.width + c0;
    uint8_t* dst = out + static_cast<size_t>(r - row0) * cols + (c0 - col0);
    size_t done = 0;
    while (done < bytes) {
      const ssize_t n = ::pread(fd_, dst + done, bytes - done, offset + done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        if (n == 0) errno = EIO;
        return IoError(path_, "read", offset + done);
      }
      done += n;
    }
  }
  return absl::OkStatus();
}

absl::Status ByteGridFile::Write(int col0, int row0, int cols, int rows, const uint8_t* data,
                                 size_t stride) {
  const int c0 = std::max(col0, 0), c1 = std::min(col0 + cols, frame_.width);
  if (c0 >= c1) return absl::OkStatus();
  const size_t bytes = static_cast<size_t>(c1 - c0);
  for (int r = std::max(row0, 0); r < std::min(row0 + rows, frame_.height); ++r) {
    const int64_t offset = static_cast<int64_t>(r) * frame_.width + c0;
    const uint8_t* src = data + static_cast<size_t>(r - row0) * stride + (c0 - col0);
    size_t done = 0;
    while (done < bytes) {
      const ssize_t n = ::pwrite(fd_, src + done, bytes - done, offset + done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return IoError(path_, "write", offset + done);
      done += n;
    }
  }
  return absl::OkStatus();
}

absl::Status ByteGridFile::Sync() {
  if (::fdatasync(fd_) != 0) return IoError(path_, "fdatasync", 0);
  return absl::OkStatus();
}

}  // namespace scanforge
