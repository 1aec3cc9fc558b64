#include "services/collision/layout_map.h"

#include <cmath>
#include <limits>

#include "common/raster/grid_map.h"

namespace scanforge {
namespace {

constexpr std::array<uint8_t, 3> kPathRgb = {30, 80, 220};
constexpr std::array<uint8_t, 3> kPartRgb = {220, 0, 0};
constexpr std::array<uint8_t, 3> kPartBoxRgb = {255, 140, 0};
constexpr std::array<uint8_t, 3> kZoneRgb = {200, 0, 200};
constexpr std::array<uint8_t, 3> kNoFloorRgb = {255, 255, 255};
// Markers are squares this many pixels either side of the witness.
constexpr int kMarkerPx = 3;

std::array<uint8_t, 3> KindRgb(CollisionEvent::Kind kind) {
  switch (kind) {
    case CollisionEvent::Kind::kSafetyZone:
      return kZoneRgb;
    case CollisionEvent::Kind::kPartObb:
      return kPartBoxRgb;
    case CollisionEvent::Kind::kPart:
      return kPartRgb;
  }
  return kPartRgb;
}

}  // namespace

absl::StatusOr<std::string> RenderLayoutMap(const FloorSurface& floor,
                                            const std::vector<const PathCheck*>& paths) {
  const HeightGrid& grid = floor.grid();
  const InMemoryGridSource source(grid);
  MapLayoutOptions options;
  options.max_map_pixels = 2048;
  if (absl::Status s = ValidateMapLayoutOptions(grid.frame(), options); !s.ok()) return s;
  const MapLayout layout = PlanMapLayout(grid.frame(), options);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (float z : grid.values()) {
    if (!std::isfinite(z)) continue;
    low = std::min<double>(low, z);
    high = std::max<double>(high, z);
  }
  const double span = high > low ? high - low : 1;
  absl::StatusOr<Canvas> canvas =
      DrawGridMap(source, layout, [&](const float* cells, size_t, int, int) {
        if (!std::isfinite(cells[0])) return kNoFloorRgb;
        const auto grey = static_cast<uint8_t>(120 + 100 * (cells[0] - low) / span);
        return std::array<uint8_t, 3>{grey, grey, grey};
      });
  if (!canvas.ok()) return canvas.status();
  const auto pixel = [&](const Eigen::Vector3d& p, int* x, int* y) {
    CellToPixel(layout, grid.frame().ColumnOf(p.x()), grid.frame().RowOf(p.y()), x, y);
  };
  Canvas map = canvas->Crop(0, 0, layout.map_width_px, layout.map_height_px);
  for (const PathCheck* path : paths) {
    for (size_t i = 1; i < path->poses.size(); ++i) {
      int x0, y0, x1, y1;
      pixel(path->poses[i - 1].position, &x0, &y0);
      pixel(path->poses[i].position, &x1, &y1);
      map.Line(x0, y0, x1, y1, kPathRgb);
    }
  }
  for (const PathCheck* path : paths) {
    for (const PoseResult& result : path->results) {
      for (const CollisionEvent& event : result.events) {
        int x, y;
        pixel(event.point, &x, &y);
        map.Rectangle(x - kMarkerPx, y - kMarkerPx, x + kMarkerPx, y + kMarkerPx,
                      KindRgb(event.kind), Canvas::kFilled);
      }
    }
  }
  DrawSwatchLegend(*canvas, layout, "collisions",
                   {{.rgb = kPathRgb, .label = "path"},
                    {.rgb = kZoneRgb, .label = "safety zone"},
                    {.rgb = kPartBoxRgb, .label = "part box"},
                    {.rgb = kPartRgb, .label = "part"}});
  DrawScaleBar(*canvas, layout, options, MetresPerPixel(grid.frame(), layout));
  return canvas->EncodePng();
}

}  // namespace scanforge
