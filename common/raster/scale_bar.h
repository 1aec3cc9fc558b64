#ifndef SCANFORGE_COMMON_RASTER_SCALE_BAR_H_
#define SCANFORGE_COMMON_RASTER_SCALE_BAR_H_

#include "common/raster/canvas.h"
#include "common/raster/map_layout.h"

namespace scanforge {

// Into the band below the map (nothing without options.scale_bar): a bar of a round number of
// metres or centimetres, at most 40 % of the map wide, with its length written beside it.
void DrawScaleBar(Canvas& canvas, const MapLayout& layout, const MapLayoutOptions& options,
                  double metres_per_pixel);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_SCALE_BAR_H_
