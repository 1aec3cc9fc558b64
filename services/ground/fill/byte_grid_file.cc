#include "services/ground/fill/byte_grid_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/raster/cell_io.h"

namespace scanforge {
absl::StatusOr<std::unique_ptr<ByteGridFile>> ByteGridFile::Create(const std::string& path,
                                                                   const GridFrame& frame) {
  if (frame.width < 0 || frame.height < 0) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": negative grid size"));
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return CellFileError(path, "open", 0);
  std::unique_ptr<ByteGridFile> file(new ByteGridFile(path, frame, fd));
  // A file extended by truncation reads as zeros: every cell no data without writing it.
  if (::ftruncate(fd, frame.cells()) != 0) return CellFileError(path, "truncate", frame.cells());
  return file;
}

ByteGridFile::~ByteGridFile() { ::close(fd_); }

absl::Status ByteGridFile::Read(int col0, int row0, int cols, int rows, uint8_t* out) const {
  std::fill(out, out + static_cast<size_t>(cols) * rows, 0);
  return ReadCellWindow(fd_, path_, frame_, 1, col0, row0, cols, rows,
                        reinterpret_cast<char*>(out));
}

absl::Status ByteGridFile::Write(int col0, int row0, int cols, int rows, const uint8_t* data,
                                 size_t stride) {
  return WriteCellWindow(fd_, path_, frame_, 1, col0, row0, cols, rows,
                         reinterpret_cast<const char*>(data), stride);
}

absl::Status ByteGridFile::Sync() {
  if (::fdatasync(fd_) != 0) return CellFileError(path_, "fdatasync", 0);
  return absl::OkStatus();
}

}  // namespace scanforge
