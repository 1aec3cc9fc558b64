#ifndef SCANFORGE_COMMON_RASTER_GRID_FILE_H_
#define SCANFORGE_COMMON_RASTER_GRID_FILE_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/raster/grid_source.h"

namespace scanforge {

// A float32 raster in a file: little-endian, row-major, row 0 (south) first, no header — the
// layout of the height_grid.f32 deliverable, so the grid is written where it is delivered. Windows
// are read and written by offset (pread / pwrite); nothing is cached here (the page cache is).
// Reads and writes of disjoint windows may run on different threads.
class GridFile : public GridSource {
 public:
  // A new file of `frame`'s size, every cell NaN; an existing file is replaced.
  static absl::StatusOr<std::unique_ptr<GridFile>> Create(const std::string& path,
                                                          const GridFrame& frame);
  // An existing file written for `frame` (its size must match).
  static absl::StatusOr<std::unique_ptr<GridFile>> Open(const std::string& path,
                                                        const GridFrame& frame);
  ~GridFile() override;
  GridFile(const GridFile&) = delete;
  GridFile& operator=(const GridFile&) = delete;

  const GridFrame& frame() const override { return frame_; }
  const std::string& path() const { return path_; }
  absl::Status Read(int col0, int row0, int cols, int rows, float* out) const override;

  // Cells [col0, col0 + cols) × [row0, row0 + rows) from `data` (row r of the block at
  // data + r * stride); the part outside the frame is ignored.
  absl::Status Write(int col0, int row0, int cols, int rows, const float* data, size_t stride);
  // The part of `window` (framed as SubFrame(frame(), col0, row0, ...)) that lies in
  // [col0 + inner_col0, ...) : cells [inner_col0, inner_col0 + cols) × [inner_row0, ...) of it.
  absl::Status WriteWindow(const HeightGrid& window, int col0, int row0, int inner_col0,
                           int inner_row0, int cols, int rows);

  // Flushes to the disk (the deliverable is complete).
  absl::Status Sync();

 private:
  GridFile(std::string path, const GridFrame& frame, int fd)
      : path_(std::move(path)), frame_(frame), fd_(fd) {}

  std::string path_;
  GridFrame frame_;
  int fd_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_GRID_FILE_H_
