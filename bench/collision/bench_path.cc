#include "bench/collision/bench_path.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace scanforge {
namespace {

bool OnFloor(const FloorSurface& floor, double x0, double y0, double x1, double y1) {
  const int samples = static_cast<int>(std::hypot(x1 - x0, y1 - y0) / 0.02) + 1;
  for (int i = 0; i <= samples; ++i) {
    const double t = static_cast<double>(i) / samples;
    const double x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
    // What a pose needs: a height and a normal (CollisionParams.normal_baseline's default).
    if (!floor.HeightAt(x, y) || !floor.NormalAt(x, y, 0.25)) return false;
  }
  return true;
}

std::string Line(double x0, double y0, double x1, double y1) {
  return absl::StrFormat(R"({"type": "line", "from": [%.3f, %.3f], "to": [%.3f, %.3f]})", x0, y0,
                         x1, y1);
}

}  // namespace

std::string SerpentinePath(const FloorSurface& floor, double length, double step) {
  const GridFrame& frame = floor.frame();
  // In whole millimetres, as path.json gives them, so that the check sees the path's samples.
  const auto mm = [](double v) { return std::round(v * 1e3) / 1e3; };
  const double x_lo = mm(frame.origin_x + 1.5),
               x_hi = mm(frame.origin_x + frame.width * frame.resolution - 1.5);
  const double y_lo = mm(frame.origin_y + 1.5),
               y_hi = mm(frame.origin_y + frame.height * frame.resolution - 1.5);
  const double aisle = x_hi - x_lo;
  const int aisles = std::max(2, static_cast<int>(std::ceil(length / (aisle + 1))));
  const double spacing = (y_hi - y_lo) / (aisles - 1);
  std::vector<double> ys;
  for (int i = 0; i < aisles; ++i) {
    double y = mm(y_lo + i * spacing);
    // Nudged until the aisle misses every hole in the floor (racks' feet, pits).
    for (int k = 1; k < 40 && !OnFloor(floor, x_lo, y, x_hi, y); ++k) {
      y = mm(y_lo + i * spacing + (k % 2 == 1 ? 1 : -1) * 0.05 * ((k + 1) / 2));
    }
    ys.push_back(y);
  }
  std::vector<std::string> segments;
  double left = length;
  for (int i = 0; i < aisles && left > 0; ++i) {
    const bool east = i % 2 == 0;
    const double from = east ? x_lo : x_hi;
    const double run = std::min(aisle, left);
    const double to = mm(east ? from + run : from - run);
    segments.push_back(Line(from, ys[i], to, ys[i]));
    left -= run;
    if (i + 1 < aisles && left > 0) {
      const double link = mm(std::min(ys[i + 1] - ys[i], left));
      segments.push_back(Line(to, ys[i], to, ys[i] + link));
      left -= link;
    }
  }
  return absl::StrCat(R"({"step": )", step, R"(, "segments": [)", absl::StrJoin(segments, ", "),
                      "]}");
}

}  // namespace scanforge
