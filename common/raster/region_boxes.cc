#include "common/raster/region_boxes.h"

#include <algorithm>

namespace scanforge {

void DrawRegionBoxes(Canvas& canvas, const MapLayout& layout, const std::vector<RegionBox>& boxes,
                     const std::array<uint8_t, 3>& rgb) {
  const int thickness = std::max(1, std::min(layout.map_width_px, layout.map_height_px) / 500);
  Canvas map = canvas.Crop(0, 0, layout.map_width_px, layout.map_height_px);
  for (const RegionBox& box : boxes) {
    int left, top, right, bottom;
    CellToPixel(layout, box.cells.col0, box.cells.row0 + box.cells.rows - 1, &left, &top);
    CellToPixel(layout, box.cells.col0 + box.cells.cols - 1, box.cells.row0, &right, &bottom);
    for (int i = 1; i <= thickness; ++i) {
      map.Rectangle(left - i, top - i, right + i, bottom + i, rgb);
    }
    int text_y = top - thickness - 3;
    const int text_height = Canvas::TextHeight(box.label);
    if (text_y - text_height < 0) text_y = bottom + thickness + 3 + text_height;
    map.Text(box.label, std::max(0, left - thickness), text_y, rgb);
  }
}

}  // namespace scanforge
