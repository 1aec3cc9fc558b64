#include "services/ground/floor_surface.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"

namespace scanforge {

absl::StatusOr<FloorSurface> FloorSurface::Resample(const GridSource& source, double resolution) {
  const GridFrame& in = source.frame();
  if (!(resolution > 0)) {
    return absl::InvalidArgumentError(absl::StrCat("floor resolution: ", resolution, " m"));
  }
  const int factor = std::max(1, static_cast<int>(std::lround(resolution / in.resolution)));
  GridFrame out{.origin_x = in.origin_x,
                .origin_y = in.origin_y,
                .resolution = in.resolution * factor,
                .width = (in.width + factor - 1) / factor,
                .height = (in.height + factor - 1) / factor};
  HeightGrid grid(out);
  std::vector<float> band(static_cast<size_t>(in.width) * factor);
  std::vector<double> sum(out.width);
  std::vector<int> count(out.width);
  for (int row = 0; row < out.height; ++row) {
    const int rows = std::min(factor, in.height - row * factor);
    if (absl::Status s = source.Read(0, row * factor, in.width, rows, band.data()); !s.ok()) {
      return s;
    }
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(count.begin(), count.end(), 0);
    for (int r = 0; r < rows; ++r) {
      const float* line = band.data() + static_cast<size_t>(r) * in.width;
      for (int col = 0; col < in.width; ++col) {
        if (std::isnan(line[col])) continue;
        sum[col / factor] += line[col];
        ++count[col / factor];
      }
    }
    for (int col = 0; col < out.width; ++col) {
      if (count[col] > 0) grid.at(col, row) = static_cast<float>(sum[col] / count[col]);
    }
  }
  return FloorSurface(std::move(grid));
}

std::optional<double> FloorSurface::HeightAt(double x, double y) const {
  const GridFrame& f = grid_.frame();
  const double u = (x - f.origin_x) / f.resolution - 0.5;
  const double v = (y - f.origin_y) / f.resolution - 0.5;
  const int c0 = static_cast<int>(std::floor(u)), r0 = static_cast<int>(std::floor(v));
  const double fu = u - c0, fv = v - r0;
  double weighted = 0, weights = 0, plain = 0;
  int valid = 0;
  for (int dr = 0; dr < 2; ++dr) {
    for (int dc = 0; dc < 2; ++dc) {
      const int col = std::clamp(c0 + dc, 0, f.width - 1);
      const int row = std::clamp(r0 + dr, 0, f.height - 1);
      if (f.width == 0 || f.height == 0 || !grid_.has(col, row)) continue;
      // Beyond the grid's edge the edge cell stands in, but only for a point inside its cell.
      if (!f.Contains(c0 + dc, r0 + dr) && !f.Contains(f.ColumnOf(x), f.RowOf(y))) continue;
      const double w = (dc ? fu : 1 - fu) * (dr ? fv : 1 - fv);
      weighted += w * grid_.at(col, row);
      weights += w;
      plain += grid_.at(col, row);
      ++valid;
    }
  }
  if (valid == 0) return std::nullopt;
  if (valid == 4 || weights > 1e-9) return weighted / (valid == 4 ? 1.0 : weights);
  return plain / valid;
}

std::optional<Eigen::Vector3d> FloorSurface::NormalAt(double x, double y, double baseline) const {
  const double h = std::max(baseline, grid_.frame().resolution);
  const std::optional<double> east = HeightAt(x + h, y), west = HeightAt(x - h, y);
  const std::optional<double> north = HeightAt(x, y + h), south = HeightAt(x, y - h);
  if (!east || !west || !north || !south) return std::nullopt;
  const Eigen::Vector3d normal(-(*east - *west) / (2 * h), -(*north - *south) / (2 * h), 1.0);
  return normal.normalized();
}

}  // namespace scanforge
