#include "services/scanplan/coverage_map.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/raster/canvas.h"
#include "common/raster/grid_map.h"
#include "common/raster/legend.h"
#include "common/raster/scale_bar.h"

namespace scanforge {
namespace {

constexpr float kNoFloor = -1;
constexpr float kSegment = -2;
constexpr std::array<uint8_t, 3> kWhite = {255, 255, 255};
constexpr std::array<uint8_t, 3> kRed = {220, 0, 0};
constexpr std::array<uint8_t, 3> kPink = {240, 150, 150};
constexpr std::array<uint8_t, 3> kGrey = {200, 200, 200};
constexpr std::array<uint8_t, 3> kBlack = {0, 0, 0};
constexpr std::array<uint8_t, 3> kStation = {0, 70, 200};
constexpr std::array<uint8_t, 3> kRoute = {60, 140, 255};

// The plan's cells seen on a finer frame, each cell `k` × `k` pixels: g / R δ² on the floor,
// kSegment on segments, kNoFloor elsewhere, so the shared map drawing can upsample them.
class CoverageSource : public GridSource {
 public:
  CoverageSource(const ScanPlan& plan, int k) : plan_(plan), k_(k) {
    const GridFrame& g = plan.grid.frame;
    frame_ = {g.origin_x, g.origin_y, g.resolution / k, g.width * k, g.height * k};
  }
  const GridFrame& frame() const override { return frame_; }
  absl::Status Read(int col0, int row0, int cols, int rows, float* out) const override {
    const PlanGrid& g = plan_.grid;
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const int col = (col0 + c) / k_, row = (row0 + r) / k_;
        float v = kNoFloor;
        if (col0 + c >= 0 && row0 + r >= 0 && g.frame.Contains(col, row)) {
          const int64_t cell = g.Index(col, row);
          if (g.Is(cell, kSegmentCell)) {
            v = kSegment;
          } else if (g.Is(cell, kFloorCell)) {
            v = static_cast<float>(plan_.lines[cell] / plan_.target);
          }
        }
        out[static_cast<size_t>(r) * cols + c] = v;
      }
    }
    return absl::OkStatus();
  }

 private:
  const ScanPlan& plan_;
  int k_;
  GridFrame frame_;
};

std::array<uint8_t, 3> Shade(float v) {
  if (v == kSegment) return kBlack;
  if (v < 0) return kGrey;
  if (v >= 1) return kWhite;
  // From red (no lines) towards white (all R δ² of them).
  const double t = std::clamp(static_cast<double>(v), 0.0, 1.0);
  return {static_cast<uint8_t>(220 + 35 * t), static_cast<uint8_t>(255 * t * 0.8),
          static_cast<uint8_t>(255 * t * 0.8)};
}

}  // namespace

absl::StatusOr<std::string> RenderCoverageMap(const ScanPlan& plan, int pixels_per_cell) {
  const GridFrame& g = plan.grid.frame;
  int k = std::max(1, pixels_per_cell);
  MapLayoutOptions options;
  while (k > 1 && std::max(g.width, g.height) * k > options.max_map_pixels) --k;
  const CoverageSource source(plan, k);
  if (absl::Status s = ValidateMapLayoutOptions(source.frame(), options); !s.ok()) return s;
  const MapLayout layout = PlanMapLayout(source.frame(), options);
  absl::StatusOr<Canvas> canvas = DrawGridMap(
      source, layout, [](const float* cells, size_t, int, int) { return Shade(cells[0]); });
  if (!canvas.ok()) return canvas.status();
  Canvas map = canvas->Crop(0, 0, layout.map_width_px, layout.map_height_px);
  const auto pixel = [&](double x, double y, int* px, int* py) {
    CellToPixel(layout, source.frame().ColumnOf(x), source.frame().RowOf(y), px, py);
  };
  for (size_t i = 1; i < plan.stations.size(); ++i) {
    int x0, y0, x1, y1;
    pixel(plan.stations[i - 1].x, plan.stations[i - 1].y, &x0, &y0);
    pixel(plan.stations[i].x, plan.stations[i].y, &x1, &y1);
    map.Line(x0, y0, x1, y1, kRoute);
  }
  const int arm = std::max(3, k + 1);
  for (size_t i = 0; i < plan.stations.size(); ++i) {
    int x, y;
    pixel(plan.stations[i].x, plan.stations[i].y, &x, &y);
    map.Line(x - arm, y - arm, x + arm, y + arm, kStation);
    map.Line(x - arm, y + arm, x + arm, y - arm, kStation);
    map.Text(absl::StrCat(i + 1), x + arm + 1, y - arm - 1, kStation);
  }
  if (options.legend) {
    DrawSwatchLegend(*canvas, layout, "coverage",
                     {{kWhite, false, "R d^2 lines"},
                      {kPink, false, "partly"},
                      {kRed, false, "no line"},
                      {kBlack, false, "segment"},
                      {kGrey, false, "no floor"},
                      {kStation, true, "station"}});
  }
  DrawScaleBar(*canvas, layout, options, MetresPerPixel(source.frame(), layout));
  return canvas->EncodePng();
}

}  // namespace scanforge
