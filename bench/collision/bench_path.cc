#include "bench/collision/bench_path.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "services/collision/exchange_json.h"
#include "services/collision/path_poses.h"

namespace scanforge {
namespace {

std::string Line(double x0, double y0, double x1, double y1) {
  return absl::StrFormat(R"({"type": "line", "from": [%.3f, %.3f], "to": [%.3f, %.3f]})", x0, y0,
                         x1, y1);
}

// Cells [col0, col1] x [row0, row1] of the floor's grid.
struct CellRect {
  int col0 = 0, row0 = 0, col1 = -1, row1 = -1;
  int64_t area() const { return int64_t{col1 - col0 + 1} * (row1 - row0 + 1); }
};

// Per cell: the cell and the cells `baseline` either side on both axes hold a height. Between
// two such neighbours on a row or column, every point has a height (its four nearest cell
// centres include them) and so have the points NormalAt reads around it.
std::vector<bool> PoseCells(const FloorSurface& floor, double baseline) {
  const GridFrame& f = floor.frame();
  const HeightGrid& grid = floor.grid();
  const double h = std::max(baseline, f.resolution) / f.resolution;
  const int near = static_cast<int>(std::floor(h)), far = static_cast<int>(std::ceil(h));
  const auto has = [&](int col, int row) { return f.Contains(col, row) && grid.has(col, row); };
  std::vector<bool> ok(static_cast<size_t>(f.width) * f.height);
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      bool all = has(col, row);
      for (int d : {near, far}) {
        all =
            all && has(col + d, row) && has(col - d, row) && has(col, row + d) && has(col, row - d);
      }
      ok[static_cast<size_t>(row) * f.width + col] = all;
    }
  }
  return ok;
}

// The largest rectangle of true cells (a histogram of runs up each column, a stack per row).
CellRect LargestRectangle(const std::vector<bool>& ok, int width, int height) {
  CellRect best;
  std::vector<int> run(width + 1, 0);  // run[width] = 0 flushes the stack
  std::vector<int> stack;
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      run[col] = ok[static_cast<size_t>(row) * width + col] ? run[col] + 1 : 0;
    }
    stack.clear();
    for (int col = 0; col <= width; ++col) {
      while (!stack.empty() && run[stack.back()] >= run[col]) {
        const int tall = run[stack.back()];
        stack.pop_back();
        const int left = stack.empty() ? 0 : stack.back() + 1;
        const CellRect r{.col0 = left, .row0 = row - tall + 1, .col1 = col - 1, .row1 = row};
        if (tall > 0 && r.area() > best.area()) best = r;
      }
      stack.push_back(col);
    }
  }
  return best;
}

}  // namespace

absl::StatusOr<std::string> SerpentinePath(const FloorSurface& floor, double length, double step,
                                           double normal_baseline) {
  const GridFrame& f = floor.frame();
  const CellRect cells = LargestRectangle(PoseCells(floor, normal_baseline), f.width, f.height);
  // One cell in from each side, so that rounding to whole millimetres (as path.json gives
  // them) keeps every sample between two pose cells.
  if (cells.col1 - cells.col0 < 4 || cells.row1 - cells.row0 < 4) {
    return absl::FailedPreconditionError("f_g has no rectangle of 5 x 5 cells to drive in");
  }
  const auto mm = [](double v) { return std::round(v * 1e3) / 1e3; };
  const auto centre_x = [&](int col) { return f.origin_x + (col + 0.5) * f.resolution; };
  const auto centre_y = [&](int row) { return f.origin_y + (row + 0.5) * f.resolution; };
  double x_lo = mm(centre_x(cells.col0 + 1)), x_hi = mm(centre_x(cells.col1 - 1));
  double y_lo = mm(centre_y(cells.row0 + 1)), y_hi = mm(centre_y(cells.row1 - 1));
  // Aisles along the longer side: along x here, the coordinates swapped back when written.
  const bool along_y = y_hi - y_lo > x_hi - x_lo;
  if (along_y) {
    std::swap(x_lo, y_lo);
    std::swap(x_hi, y_hi);
  }
  const auto line = [&](double a0, double b0, double a1, double b1) {
    return along_y ? Line(b0, a0, b1, a1) : Line(a0, b0, a1, b1);
  };
  const double aisle = x_hi - x_lo, across = y_hi - y_lo;
  // n aisles and the links between them: n · aisle + across.
  const int lanes_fit = static_cast<int>(std::floor(across / f.resolution)) + 1;
  const int aisles =
      std::clamp(static_cast<int>(std::ceil((length - across) / aisle)), 2, std::max(2, lanes_fit));
  std::vector<double> ys;
  for (int i = 0; i < aisles; ++i) ys.push_back(mm(y_lo + across * i / (aisles - 1)));
  std::vector<std::string> segments;
  double left = length;
  for (int i = 0; i < aisles && left > 0; ++i) {
    const bool forth = i % 2 == 0;
    const double from = forth ? x_lo : x_hi;
    const double run = std::min(aisle, left);
    const double to = mm(forth ? from + run : from - run);
    segments.push_back(line(from, ys[i], to, ys[i]));
    left -= run;
    if (i + 1 < aisles && left > 0) {
      const double link = mm(std::min(ys[i + 1] - ys[i], left));
      segments.push_back(line(to, ys[i], to, ys[i] + link));
      left -= link;
    }
  }
  std::string json =
      absl::StrCat(R"({"step": )", step, R"(, "segments": [)", absl::StrJoin(segments, ", "), "]}");
  // The service's own check of every sample.
  absl::StatusOr<PathDocument> path = ParsePathJson(json);
  if (!path.ok()) return path.status();
  PoseOptions options;
  options.normal_baseline = normal_baseline;
  absl::StatusOr<std::vector<VehiclePose>> poses = PathPoses(*path, floor, options);
  if (!poses.ok()) {
    return absl::FailedPreconditionError(
        absl::StrCat("the serpentine left the floor: ", poses.status().message()));
  }
  if (left > 1e-6) {
    return absl::FailedPreconditionError(
        absl::StrFormat("the floor's largest rectangle (%.2f x %.2f m) holds %.1f m of "
                        "serpentine, not %.1f m",
                        aisle, across, length - left, length));
  }
  return json;
}

std::vector<VehiclePose> FloorGridPoses(const FloorSurface& floor, double spacing, int headings,
                                        double normal_baseline) {
  const GridFrame& f = floor.frame();
  std::vector<VehiclePose> poses;
  for (double y = f.origin_y + spacing / 2; y < f.origin_y + f.height * f.resolution;
       y += spacing) {
    for (double x = f.origin_x + spacing / 2; x < f.origin_x + f.width * f.resolution;
         x += spacing) {
      const std::optional<double> z = floor.HeightAt(x, y);
      const std::optional<Eigen::Vector3d> up = floor.NormalAt(x, y, normal_baseline);
      if (!z || !up) continue;
      for (int h = 0; h < headings; ++h) {
        const double heading = 2 * std::numbers::pi * h / headings;
        poses.push_back({.sample = static_cast<int>(poses.size()),
                         .position = Eigen::Vector3d(x, y, *z),
                         .rotation = FrameOnFloor({std::cos(heading), std::sin(heading), 0}, *up)});
      }
    }
  }
  return poses;
}

}  // namespace scanforge
