#include "common/raster/scale_bar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "absl/strings/str_format.h"

namespace scanforge {
namespace {

// The largest 1-2-5 value not above `value` (> 0).
double RoundDown125(double value) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(value)));
  const double f = value / magnitude;
  return (f >= 5 ? 5 : f >= 2 ? 2 : 1) * magnitude;
}

}  // namespace

void DrawScaleBar(Canvas& canvas, const MapLayout& layout, const MapLayoutOptions& options,
                  double metres_per_pixel) {
  if (!options.scale_bar) return;
  constexpr std::array<uint8_t, 3> kBlack = {0, 0, 0};
  const int band_top = canvas.height() - options.scale_bar_height_px;
  const double max_metres = 0.4 * std::max(layout.map_width_px, 40) * metres_per_pixel;
  const double metres = RoundDown125(max_metres);
  const int length = std::max(1, static_cast<int>(std::lround(metres / metres_per_pixel)));
  const int x0 = 10;
  const int y = band_top + options.scale_bar_height_px / 2 + 4;
  canvas.Rectangle(x0, y - 4, x0 + length, y, kBlack, Canvas::kFilled);
  const std::string label =
      metres >= 1 ? absl::StrFormat("%g m", metres) : absl::StrFormat("%g cm", metres * 100);
  canvas.Text(label, x0 + length + 6, y, kBlack);
}

}  // namespace scanforge
