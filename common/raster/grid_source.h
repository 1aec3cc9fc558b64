#ifndef SCANFORGE_COMMON_RASTER_GRID_SOURCE_H_
#define SCANFORGE_COMMON_RASTER_GRID_SOURCE_H_

#include <cstdint>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/raster/height_grid.h"

namespace scanforge {

// A float32 raster on a GridFrame that is read a window at a time, so that the passes over a
// floor's grid (gap filling, deviation, regions, flatness, maps) hold a band or a block of it, not
// the whole floor: a survey's grid at 1 cm is 4 bytes a cell, 400 MB for 10 000 m².
class GridSource {
 public:
  virtual ~GridSource() = default;

  virtual const GridFrame& frame() const = 0;

  // Cells [col0, col0 + cols) × [row0, row0 + rows) into `out`, row-major (rows × cols, the
  // southernmost row first); cells outside the frame read as NaN. cols, rows >= 0.
  virtual absl::Status Read(int col0, int row0, int cols, int rows, float* out) const = 0;
};

// A HeightGrid read through the GridSource interface (tests, small grids).
class InMemoryGridSource : public GridSource {
 public:
  explicit InMemoryGridSource(const HeightGrid& grid) : grid_(grid) {}

  const GridFrame& frame() const override { return grid_.frame(); }
  absl::Status Read(int col0, int row0, int cols, int rows, float* out) const override;

 private:
  const HeightGrid& grid_;
};

// The frame of cells [col0, col0 + cols) × [row0, row0 + rows) of `frame`.
GridFrame SubFrame(const GridFrame& frame, int col0, int row0, int cols, int rows);

// A window of `source` as a HeightGrid framed by SubFrame (NaN outside the source's frame).
absl::StatusOr<HeightGrid> ReadWindow(const GridSource& source, int col0, int row0, int cols,
                                      int rows);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_GRID_SOURCE_H_
