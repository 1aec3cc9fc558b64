#include "common/raster/color_scale.h"

#include <algorithm>
#include <cmath>

namespace scanforge {
namespace {

// Control points of the scale: a saturated blue through a light neutral to a saturated red,
// interpolated linearly in RGB. Sampled from Moreland's description of the diverging map
// ("Diverging Color Maps for Scientific Visualization", 2009); nine stops keep the neutral
// middle from washing out.
constexpr std::array<std::array<double, 3>, 9> kStops = {{
    {59, 76, 192},
    {98, 130, 234},
    {141, 176, 254},
    {184, 208, 249},
    {221, 221, 221},
    {245, 196, 173},
    {244, 154, 123},
    {222, 96, 77},
    {180, 4, 38},
}};

}  // namespace

std::array<uint8_t, 3> CoolToWarm(double t) {
  if (!std::isfinite(t)) t = 0.5;
  t = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), kStops.size() - 2);
  const double f = t - static_cast<double>(i);
  std::array<uint8_t, 3> rgb;
  for (int c = 0; c < 3; ++c) {
    rgb[c] =
        static_cast<uint8_t>(std::lround(kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c])));
  }
  return rgb;
}

}  // namespace scanforge
