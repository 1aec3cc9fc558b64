#ifndef SCANFORGE_COMMON_RASTER_REGION_BOXES_H_
#define SCANFORGE_COMMON_RASTER_REGION_BOXES_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/raster/canvas.h"
#include "common/raster/grid_blocks.h"
#include "common/raster/map_layout.h"

namespace scanforge {

// A rectangle of cells to mark on a map, with the label written by it.
struct RegionBox {
  GridBlock cells;  // cols, rows >= 1
  std::string label;
};

// Each box drawn in `rgb` just outside its cells (the box's inner edge is the pixel row / column
// next to the outermost cells), thicker on larger maps so that it stays visible, with its label
// above it (below where above leaves the map). Clipped to the map: nothing spills onto the legend.
void DrawRegionBoxes(Canvas& canvas, const MapLayout& layout, const std::vector<RegionBox>& boxes,
                     const std::array<uint8_t, 3>& rgb);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_REGION_BOXES_H_
