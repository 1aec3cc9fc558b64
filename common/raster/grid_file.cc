#include "common/raster/grid_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/raster/cell_io.h"

namespace scanforge {
namespace {

static_assert(sizeof(float) == 4, "float32 cells");

}  // namespace

absl::StatusOr<std::unique_ptr<GridFile>> GridFile::Create(const std::string& path,
                                                           const GridFrame& frame) {
  if (frame.width < 0 || frame.height < 0) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": negative grid size"));
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return CellFileError(path, "open", 0);
  std::unique_ptr<GridFile> file(new GridFile(path, frame, fd));
  // NaN rows, a few MB at a time.
  const int rows_per_write = std::max(1, (4 << 20) / std::max(1, frame.width) / 4);
  std::vector<float> nan(static_cast<size_t>(frame.width) * rows_per_write, HeightGrid::kNoData);
  for (int row = 0; row < frame.height; row += rows_per_write) {
    const int rows = std::min(rows_per_write, frame.height - row);
    if (absl::Status s = file->Write(0, row, frame.width, rows, nan.data(), frame.width); !s.ok()) {
      return s;
    }
  }
  return file;
}

absl::StatusOr<std::unique_ptr<GridFile>> GridFile::Open(const std::string& path,
                                                         const GridFrame& frame) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return CellFileError(path, "open", 0);
  std::unique_ptr<GridFile> file(new GridFile(path, frame, fd));
  struct stat st;
  if (::fstat(fd, &st) != 0) return CellFileError(path, "stat", 0);
  if (st.st_size != frame.cells() * 4) {
    return absl::DataLossError(absl::StrCat(path, ": ", st.st_size, " bytes, expected ",
                                            frame.cells() * 4, " for ", frame.width, " x ",
                                            frame.height, " float32 cells"));
  }
  return file;
}

GridFile::~GridFile() { ::close(fd_); }

absl::Status GridFile::Read(int col0, int row0, int cols, int rows, float* out) const {
  std::fill(out, out + static_cast<size_t>(cols) * rows, HeightGrid::kNoData);
  return ReadCellWindow(fd_, path_, frame_, sizeof(float), col0, row0, cols, rows,
                        reinterpret_cast<char*>(out));
}

absl::Status GridFile::Write(int col0, int row0, int cols, int rows, const float* data,
                             size_t stride) {
  return WriteCellWindow(fd_, path_, frame_, sizeof(float), col0, row0, cols, rows,
                         reinterpret_cast<const char*>(data), stride);
}

absl::Status GridFile::WriteWindow(const HeightGrid& window, int col0, int row0, int inner_col0,
                                   int inner_row0, int cols, int rows) {
  if (inner_col0 < 0 || inner_row0 < 0 || inner_col0 + cols > window.width() ||
      inner_row0 + rows > window.height()) {
    return absl::InvalidArgumentError(absl::StrCat(path_, ": window part out of the window"));
  }
  if (cols == 0 || rows == 0) return absl::OkStatus();
  return Write(col0 + inner_col0, row0 + inner_row0, cols, rows,
               &window.values()[static_cast<size_t>(inner_row0) * window.width() + inner_col0],
               window.width());
}

absl::Status GridFile::Sync() {
  if (::fdatasync(fd_) != 0) return CellFileError(path_, "fdatasync", 0);
  return absl::OkStatus();
}

}  // namespace scanforge
