#ifndef SCANFORGE_COMMON_RASTER_HEIGHT_GRID_H_
#define SCANFORGE_COMMON_RASTER_HEIGHT_GRID_H_

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace scanforge {

// Where a raster lies on the xy plane. Cell (col, row) covers
// [origin_x + col * resolution, +resolution) x [origin_y + row * resolution, +resolution):
// row 0 is the southernmost (lowest y) row, as in the survey's world frame.
struct GridFrame {
  double origin_x = 0;
  double origin_y = 0;
  double resolution = 0.01;  // metres per cell
  int width = 0;             // columns
  int height = 0;            // rows

  int64_t cells() const { return static_cast<int64_t>(width) * height; }
  double CenterX(int col) const { return origin_x + (col + 0.5) * resolution; }
  double CenterY(int row) const { return origin_y + (row + 0.5) * resolution; }
  int ColumnOf(double x) const { return static_cast<int>(std::floor((x - origin_x) / resolution)); }
  int RowOf(double y) const { return static_cast<int>(std::floor((y - origin_y) / resolution)); }
  bool Contains(int col, int row) const {
    return col >= 0 && row >= 0 && col < width && row < height;
  }
  bool operator==(const GridFrame&) const = default;
};

// Floor heights (world z, metres) on a GridFrame, row-major; NaN marks a cell without data.
class HeightGrid {
 public:
  static constexpr float kNoData = std::numeric_limits<float>::quiet_NaN();

  HeightGrid() = default;
  explicit HeightGrid(const GridFrame& frame)
      : frame_(frame), z_(static_cast<size_t>(frame.cells()), kNoData) {}

  const GridFrame& frame() const { return frame_; }
  int width() const { return frame_.width; }
  int height() const { return frame_.height; }

  float at(int col, int row) const { return z_[Index(col, row)]; }
  float& at(int col, int row) { return z_[Index(col, row)]; }
  bool has(int col, int row) const { return !std::isnan(at(col, row)); }

  const std::vector<float>& values() const { return z_; }
  std::vector<float>& values() { return z_; }

 private:
  size_t Index(int col, int row) const {
    return static_cast<size_t>(row) * static_cast<size_t>(frame_.width) + static_cast<size_t>(col);
  }

  GridFrame frame_;
  std::vector<float> z_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_HEIGHT_GRID_H_
