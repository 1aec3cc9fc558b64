#ifndef SCANFORGE_COMMON_RASTER_CELL_IO_H_
#define SCANFORGE_COMMON_RASTER_CELL_IO_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "common/raster/height_grid.h"

namespace scanforge {

// Window reads and writes of a raster file: `frame`'s cells, row-major, row 0 first, no header,
// `cell_bytes` each, by offset (pread / pwrite), so disjoint windows may be used from several
// threads. The typed files (GridFile's float32 heights, ByteGridFile's codes) are built on these.

// Cells [col0, col0 + cols) × [row0, row0 + rows) into `out` (rows × cols cells, row-major); the
// caller fills `out` with its no-data value first, which the cells outside the frame keep.
absl::Status ReadCellWindow(int fd, const std::string& path, const GridFrame& frame,
                            size_t cell_bytes, int col0, int row0, int cols, int rows, char* out);
// The same cells from `data` (row r at data + r * stride_cells cells); the part outside the
// frame is ignored.
absl::Status WriteCellWindow(int fd, const std::string& path, const GridFrame& frame,
                             size_t cell_bytes, int col0, int row0, int cols, int rows,
                             const char* data, size_t stride_cells);

// UNAVAILABLE naming the file, what failed, where, and errno's text.
absl::Status CellFileError(const std::string& path, absl::string_view what, int64_t offset);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_CELL_IO_H_
