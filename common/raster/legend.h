#ifndef SCANFORGE_COMMON_RASTER_LEGEND_H_
#define SCANFORGE_COMMON_RASTER_LEGEND_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/raster/canvas.h"
#include "common/raster/map_layout.h"

namespace scanforge {

// A CoolToWarm bar from `low` (bottom) to `high` (top), ticked at round values in the units of
// low and high (what the title names).
struct ColorLegend {
  std::string title;
  double low = 0;
  double high = 1;
};

// One entry of a legend of discrete colours: a filled square with a black edge, or only its
// outline (the colour of a box drawn on the map).
struct LegendSwatch {
  std::array<uint8_t, 3> rgb;
  bool outline_only = false;
  std::string label;
};

// Draw into the legend panel right of the map (see MapLayout), above the scale bar if any.
void DrawColorLegend(Canvas& canvas, const MapLayout& layout, const MapLayoutOptions& options,
                     const ColorLegend& legend);
void DrawSwatchLegend(Canvas& canvas, const MapLayout& layout, const std::string& title,
                      const std::vector<LegendSwatch>& swatches);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_LEGEND_H_
