#include "common/raster/grid_source.h"

#include <algorithm>
#include <cstring>

namespace scanforge {

absl::Status InMemoryGridSource::Read(int col0, int row0, int cols, int rows, float* out) const {
  const GridFrame& f = grid_.frame();
  std::fill(out, out + static_cast<size_t>(cols) * rows, HeightGrid::kNoData);
  const int c0 = std::max(col0, 0), c1 = std::min(col0 + cols, f.width);
  if (c0 >= c1) return absl::OkStatus();
  for (int r = std::max(row0, 0); r < std::min(row0 + rows, f.height); ++r) {
    std::memcpy(out + static_cast<size_t>(r - row0) * cols + (c0 - col0),
                grid_.values().data() + static_cast<size_t>(r) * f.width + c0,
                static_cast<size_t>(c1 - c0) * sizeof(float));
  }
  return absl::OkStatus();
}

GridFrame SubFrame(const GridFrame& frame, int col0, int row0, int cols, int rows) {
  GridFrame sub = frame;
  sub.origin_x = frame.origin_x + col0 * frame.resolution;
  sub.origin_y = frame.origin_y + row0 * frame.resolution;
  sub.width = cols;
  sub.height = rows;
  return sub;
}

absl::StatusOr<HeightGrid> ReadWindow(const GridSource& source, int col0, int row0, int cols,
                                      int rows) {
  HeightGrid window(SubFrame(source.frame(), col0, row0, cols, rows));
  if (absl::Status s = source.Read(col0, row0, cols, rows, window.values().data()); !s.ok()) {
    return s;
  }
  return window;
}

}  // namespace scanforge
