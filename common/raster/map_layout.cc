#include "common/raster/map_layout.h"

#include <algorithm>
#include <cstdint>

namespace scanforge {

absl::Status ValidateMapLayoutOptions(const GridFrame& frame, const MapLayoutOptions& options) {
  if (frame.width <= 0 || frame.height <= 0) {
    return absl::InvalidArgumentError("cannot render an empty grid");
  }
  if (!(frame.resolution > 0)) {
    return absl::InvalidArgumentError("grid resolution must be > 0");
  }
  if (options.cells_per_pixel < 1 || options.max_map_pixels < 1) {
    return absl::InvalidArgumentError("cells_per_pixel and max_map_pixels must be >= 1");
  }
  if (options.legend && (options.legend_width_px < 60 || options.min_legend_height_px < 60)) {
    return absl::InvalidArgumentError("the legend needs at least 60 × 60 pixels");
  }
  if (options.scale_bar && options.scale_bar_height_px < 20) {
    return absl::InvalidArgumentError("the scale bar needs at least 20 pixels");
  }
  return absl::OkStatus();
}

MapLayout PlanMapLayout(const GridFrame& frame, const MapLayoutOptions& options) {
  MapLayout layout;
  const int64_t cap = std::max(1, options.max_map_pixels);
  int64_t cpp = std::max(1, options.cells_per_pixel);
  const int64_t width = std::max(0, frame.width);
  const int64_t height = std::max(0, frame.height);
  cpp = std::max({cpp, (width + cap - 1) / cap, (height + cap - 1) / cap});
  layout.cells_per_pixel = static_cast<int>(cpp);
  layout.map_width_px = static_cast<int>((width + cpp - 1) / cpp);
  layout.map_height_px = static_cast<int>((height + cpp - 1) / cpp);
  layout.legend_x_px = layout.map_width_px;
  layout.image_width_px = layout.map_width_px + (options.legend ? options.legend_width_px : 0);
  layout.image_height_px =
      std::max(layout.map_height_px, options.legend ? options.min_legend_height_px : 0) +
      (options.scale_bar ? options.scale_bar_height_px : 0);
  return layout;
}

}  // namespace scanforge
