#ifndef SCANFORGE_COMMON_RASTER_GRID_MAP_H_
#define SCANFORGE_COMMON_RASTER_GRID_MAP_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/raster/canvas.h"
#include "common/raster/grid_bands.h"
#include "common/raster/grid_source.h"
#include "common/raster/legend.h"
#include "common/raster/map_layout.h"
#include "common/raster/scale_bar.h"

namespace scanforge {

// A white canvas of `layout` with `source` drawn into its map: each pixel in
// colour(cells, stride, cols, rows), the {r, g, b} of the block of cells it covers (as
// ForEachMapPixel passes it). One pass over `source`, a band at a time. A template so that the
// colour, called once a pixel, is inlined.
template <typename PixelColor>
absl::StatusOr<Canvas> DrawGridMap(const GridSource& source, const MapLayout& layout,
                                   PixelColor&& colour) {
  Canvas canvas(layout.image_width_px, layout.image_height_px);
  absl::Status status = ForEachMapPixel(
      source, layout, [&](int x, int y, const float* cells, size_t stride, int cols, int rows) {
        canvas.SetPixel(x, y, colour(cells, stride, cols, rows));
      });
  if (!status.ok()) return status;
  return canvas;
}

// `source` as a PNG laid out by `options`: the map in `colour` (as DrawGridMap), `legend` (if
// options.legend) and the scale bar (if options.scale_bar). InvalidArgument where
// ValidateMapLayoutOptions says so.
template <typename PixelColor>
absl::StatusOr<std::string> RenderGridMap(const GridSource& source, const MapLayoutOptions& options,
                                          const ColorLegend& legend, PixelColor&& colour) {
  const GridFrame& frame = source.frame();
  if (absl::Status status = ValidateMapLayoutOptions(frame, options); !status.ok()) return status;
  const MapLayout layout = PlanMapLayout(frame, options);
  absl::StatusOr<Canvas> canvas = DrawGridMap(source, layout, colour);
  if (!canvas.ok()) return canvas.status();
  if (options.legend) DrawColorLegend(*canvas, layout, options, legend);
  DrawScaleBar(*canvas, layout, options, MetresPerPixel(frame, layout));
  return canvas->EncodePng();
}

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_GRID_MAP_H_
