#ifndef SCANFORGE_SERVICES_GROUND_FILL_BYTE_GRID_FILE_H_
#define SCANFORGE_SERVICES_GROUND_FILL_BYTE_GRID_FILE_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/raster/height_grid.h"

namespace scanforge {

// A one-byte-a-cell raster in a file on a GridFrame: row-major, row 0 (south) first, no header —
// the layout of the height_grid_provenance.u8 deliverable, written by offset beside the height
// grid's GridFile so that neither is held whole. Disjoint windows may be read and written from
// different threads.
class ByteGridFile {
 public:
  // A new file of `frame`'s size, every cell 0; an existing file is replaced.
  static absl::StatusOr<std::unique_ptr<ByteGridFile>> Create(const std::string& path,
                                                              const GridFrame& frame);
  ~ByteGridFile();
  ByteGridFile(const ByteGridFile&) = delete;
  ByteGridFile& operator=(const ByteGridFile&) = delete;

  const GridFrame& frame() const { return frame_; }
  const std::string& path() const { return path_; }

  // Cells [col0, col0 + cols) × [row0, row0 + rows) into `out` (rows × cols, row-major); cells
  // outside the frame read as 0.
  absl::Status Read(int col0, int row0, int cols, int rows, uint8_t* out) const;
  // The same cells from `data` (row r at data + r * stride); the part outside the frame is ignored.
  absl::Status Write(int col0, int row0, int cols, int rows, const uint8_t* data, size_t stride);
  // Flushes to the disk (the deliverable is complete).
  absl::Status Sync();

 private:
  ByteGridFile(std::string path, const GridFrame& frame, int fd)
      : path_(std::move(path)), frame_(frame), fd_(fd) {}

  std::string path_;
  GridFrame frame_;
  int fd_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_FILL_BYTE_GRID_FILE_H_
