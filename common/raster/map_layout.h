#ifndef SCANFORGE_COMMON_RASTER_MAP_LAYOUT_H_
#define SCANFORGE_COMMON_RASTER_MAP_LAYOUT_H_

#include "absl/status/status.h"
#include "common/raster/height_grid.h"

namespace scanforge {

// Every map image is laid out as
//
//   +----------------------+--------+
//   | map (north up)       | legend |   legend: legend_width_px wide, at least
//   |                      |        |           min_legend_height_px tall
//   +----------------------+--------+
//   | scale bar (metres)            |   scale_bar_height_px tall
//   +-------------------------------+
//
// on a white background; see PlanMapLayout for the exact sizes.
struct MapLayoutOptions {
  // Each map pixel covers cells_per_pixel × cells_per_pixel cells (1: one pixel per cell).
  int cells_per_pixel = 1;
  // Cap on the map's width and height in pixels; cells_per_pixel is raised until the map fits.
  int max_map_pixels = 8192;

  bool legend = true;
  int legend_width_px = 120;
  int min_legend_height_px = 240;
  bool scale_bar = true;
  int scale_bar_height_px = 40;
};

struct MapLayout {
  int cells_per_pixel = 1;
  int map_width_px = 0;  // ceil(grid width / cells_per_pixel)
  int map_height_px = 0;
  int legend_x_px = 0;      // left edge of the legend (= map_width_px)
  int image_width_px = 0;   // map_width_px + legend_width_px (if legend)
  int image_height_px = 0;  // max(map_height_px, min_legend_height_px if legend) + scale bar
};

// InvalidArgument for an empty grid, a resolution <= 0, or a legend or scale bar too small to
// draw in.
absl::Status ValidateMapLayoutOptions(const GridFrame& frame, const MapLayoutOptions& options);

// The layout of a map of `frame` under `options`.
MapLayout PlanMapLayout(const GridFrame& frame, const MapLayoutOptions& options);

// Pixel (x, y) of the map (origin top-left) that shows cell (col, row).
inline void CellToPixel(const MapLayout& layout, int col, int row, int* x, int* y) {
  *x = col / layout.cells_per_pixel;
  *y = layout.map_height_px - 1 - row / layout.cells_per_pixel;
}

inline double MetresPerPixel(const GridFrame& frame, const MapLayout& layout) {
  return frame.resolution * layout.cells_per_pixel;
}

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_MAP_LAYOUT_H_
