#include "common/raster/legend.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"
#include "common/raster/color_scale.h"

namespace scanforge {
namespace {

constexpr std::array<uint8_t, 3> kBlack = {0, 0, 0};

// A 1-2-5 step near `raw`.
double NiceStep(double raw) {
  if (!(raw > 0) || !std::isfinite(raw)) return 1;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double nice = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  return nice * magnitude;
}

std::string FormatTick(double value, double step) {
  if (std::abs(value) < step * 1e-6) value = 0;
  if (step >= 1) return absl::StrFormat("%.0f", value);
  if (step >= 0.1) return absl::StrFormat("%.1f", value);
  return absl::StrFormat("%.2f", value);
}

}  // namespace

void DrawColorLegend(Canvas& canvas, const MapLayout& layout, const MapLayoutOptions& options,
                     const ColorLegend& legend) {
  const int legend_height = canvas.height() - (options.scale_bar ? options.scale_bar_height_px : 0);
  const int x0 = layout.legend_x_px + 10;
  const int x1 = x0 + 18;
  const int top = 24;
  const int bottom = legend_height - 12;
  if (bottom - top < 10) return;
  canvas.Text(legend.title, layout.legend_x_px + 6, 14, kBlack);
  for (int y = top; y <= bottom; ++y) {
    const double t = 1.0 - static_cast<double>(y - top) / (bottom - top);
    canvas.Line(x0, y, x1, y, CoolToWarm(t));
  }
  canvas.Rectangle(x0 - 1, top - 1, x1 + 1, bottom + 1, kBlack);
  const double span = legend.high - legend.low;
  if (!(span > 0)) return;
  const int max_ticks = std::max(2, (bottom - top) / 24);
  const double step = NiceStep(span / std::min(max_ticks, 6));
  for (double v = std::ceil(legend.low / step - 1e-9) * step; v <= legend.high + step * 1e-9;
       v += step) {
    const int y = top + static_cast<int>(std::lround((legend.high - v) / span * (bottom - top)));
    canvas.Line(x1 + 1, y, x1 + 5, y, kBlack);
    canvas.Text(FormatTick(v, step), x1 + 8, y + 4, kBlack);
  }
}

void DrawSwatchLegend(Canvas& canvas, const MapLayout& layout, const std::string& title,
                      const std::vector<LegendSwatch>& swatches) {
  const int x = layout.legend_x_px + 8;
  canvas.Text(title, x - 2, 14, kBlack);
  int y = 36;
  for (const LegendSwatch& swatch : swatches) {
    if (swatch.outline_only) {
      canvas.Rectangle(x, y - 10, x + 14, y, swatch.rgb, 2);
    } else {
      canvas.Rectangle(x, y - 10, x + 14, y, swatch.rgb, Canvas::kFilled);
      canvas.Rectangle(x, y - 10, x + 14, y, kBlack);
    }
    canvas.Text(swatch.label, x + 20, y, kBlack);
    y += 20;
  }
}

}  // namespace scanforge
