#ifndef SCANFORGE_COMMON_RASTER_COLOR_SCALE_H_
#define SCANFORGE_COMMON_RASTER_COLOR_SCALE_H_

#include <array>
#include <cstdint>

namespace scanforge {

// The cool-to-warm diverging scale (blue = lowest, red = highest) that every ground deliverable
// shares, so a colour means the same height in the PNGs and in the coloured E57 (thesis §2.5.1).
// t is clamped to [0, 1]; returns {red, green, blue}.
std::array<uint8_t, 3> CoolToWarm(double t);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_COLOR_SCALE_H_
