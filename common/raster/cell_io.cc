#include "common/raster/cell_io.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace scanforge {

absl::Status CellFileError(const std::string& path, absl::string_view what, int64_t offset) {
  return absl::UnavailableError(
      absl::StrCat(path, ": ", what, " at byte offset ", offset, ": ", std::strerror(errno)));
}

absl::Status ReadCellWindow(int fd, const std::string& path, const GridFrame& frame,
                            size_t cell_bytes, int col0, int row0, int cols, int rows, char* out) {
  const int c0 = std::max(col0, 0), c1 = std::min(col0 + cols, frame.width);
  if (c0 >= c1) return absl::OkStatus();
  const size_t bytes = static_cast<size_t>(c1 - c0) * cell_bytes;
  for (int r = std::max(row0, 0); r < std::min(row0 + rows, frame.height); ++r) {
    const int64_t offset = (static_cast<int64_t>(r) * frame.width + c0) * cell_bytes;
    char* dst = out + (static_cast<size_t>(r - row0) * cols + (c0 - col0)) * cell_bytes;
    size_t done = 0;
    while (done < bytes) {
      const ssize_t n = ::pread(fd, dst + done, bytes - done, offset + done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        if (n == 0) errno = EIO;
        return CellFileError(path, "read", offset + done);
      }
      done += n;
    }
  }
  return absl::OkStatus();
}

absl::Status WriteCellWindow(int fd, const std::string& path, const GridFrame& frame,
                             size_t cell_bytes, int col0, int row0, int cols, int rows,
                             const char* data, size_t stride_cells) {
  const int c0 = std::max(col0, 0), c1 = std::min(col0 + cols, frame.width);
  if (c0 >= c1) return absl::OkStatus();
  const int r0 = std::max(row0, 0), r1 = std::min(row0 + rows, frame.height);
  const size_t bytes = static_cast<size_t>(c1 - c0) * cell_bytes;
  for (int r = r0; r < r1;) {
    // Whole rows are contiguous in the file: one write for a run of them.
    const bool whole = c0 == 0 && c1 == frame.width && stride_cells == static_cast<size_t>(cols);
    const int run = whole ? r1 - r : 1;
    const int64_t offset = (static_cast<int64_t>(r) * frame.width + c0) * cell_bytes;
    const char* src =
        data + (static_cast<size_t>(r - row0) * stride_cells + (c0 - col0)) * cell_bytes;
    const size_t total = bytes * run;
    size_t done = 0;
    while (done < total) {
      const ssize_t n = ::pwrite(fd, src + done, total - done, offset + done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return CellFileError(path, "write", offset + done);
      done += n;
    }
    r += run;
  }
  return absl::OkStatus();
}

}  // namespace scanforge
