#include "tools/simulate/floor_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace scanforge::simulate {
namespace {

// Grid lines closer than this are merged; breaks that matter (a step's 1 mm riser) are far wider.
constexpr double kMergeTolerance = 1e-5;

std::vector<double> GridLines(double lo, double hi, double spacing, std::vector<double> breaks,
                              const std::vector<std::pair<double, double>>& bands) {
  const auto cells = static_cast<int64_t>(std::ceil((hi - lo) / spacing));
  for (int64_t i = 0; i <= cells; ++i) {
    const double line = std::min(hi, lo + static_cast<double>(i) * spacing);
    const bool in_band = std::any_of(bands.begin(), bands.end(), [&](const auto& band) {
      return line > band.first && line < band.second;
    });
    if (!in_band) breaks.push_back(line);
  }
  std::vector<double> lines;
  std::sort(breaks.begin(), breaks.end());
  for (const double b : breaks) {
    if (b < lo || b > hi) continue;
    if (lines.empty() || b - lines.back() > kMergeTolerance) lines.push_back(b);
  }
  return lines;
}

}  // namespace

double AddFloorMesh(const FloorModel& floor, const Eigen::AlignedBox2d& extent, double spacing,
                    TriangleMesh* mesh) {
  const std::vector<double> xs = GridLines(extent.min().x(), extent.max().x(), spacing,
                                           floor.Breaks(Axis::kX), floor.Bands(Axis::kX));
  const std::vector<double> ys = GridLines(extent.min().y(), extent.max().y(), spacing,
                                           floor.Breaks(Axis::kY), floor.Bands(Axis::kY));
  const auto base = static_cast<uint32_t>(mesh->vertices.size());
  double lowest = std::numeric_limits<double>::infinity();
  for (const double y : ys) {
    for (const double x : xs) {
      const double z = floor.Height(x, y);
      lowest = std::min(lowest, z);
      mesh->AddVertex({x, y, z});
    }
  }
  const auto nx = static_cast<uint32_t>(xs.size());
  for (uint32_t j = 0; j + 1 < ys.size(); ++j) {
    for (uint32_t i = 0; i + 1 < nx; ++i) {
      const double cx = (xs[i] + xs[i + 1]) / 2, cy = (ys[j] + ys[j + 1]) / 2;
      const Label label =
          floor.OnRamp(cx) || floor.OnPitSide(cx, cy) ? Label::kRamp : Label::kFloor;
      const uint32_t a = base + j * nx + i;
      if (floor.FoldsNorthWestToSouthEast(cx, cy)) {
        mesh->AddQuad(a + 1, a + 1 + nx, a + nx, a, label);
      } else {
        mesh->AddQuad(a, a + 1, a + 1 + nx, a + nx, label);
      }
    }
  }
  return lowest;
}

}  // namespace scanforge::simulate
