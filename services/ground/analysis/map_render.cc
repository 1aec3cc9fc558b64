#include "services/ground/analysis/map_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/raster/canvas.h"
#include "common/raster/color_scale.h"
#include "common/raster/grid_bands.h"
#include "common/raster/grid_map.h"
#include "common/raster/histogram.h"
#include "common/raster/legend.h"
#include "common/raster/region_boxes.h"
#include "common/raster/scale_bar.h"

namespace scanforge {
namespace {

// The bins behind the quantiles: 0.01 mm is far below what a colour scale shows.
constexpr double kHistogramBinM = 1e-5;

absl::Status ValidateOptions(const GridFrame& frame, const MapRenderOptions& options) {
  if (absl::Status status = ValidateMapLayoutOptions(frame, options); !status.ok()) return status;
  if (!(options.deviation_percentile > 0 && options.deviation_percentile <= 1)) {
    return absl::InvalidArgumentError("deviation_percentile must be in (0, 1]");
  }
  if (options.deviation_range_mm &&
      !(std::isfinite(*options.deviation_range_mm) && *options.deviation_range_mm > 0)) {
    return absl::InvalidArgumentError("deviation_range_mm must be > 0");
  }
  for (const std::optional<double>& h : {options.min_height_m, options.max_height_m}) {
    if (h && !std::isfinite(*h)) return absl::InvalidArgumentError("height range must be finite");
  }
  if (!std::isfinite(options.tolerance_m) || options.tolerance_m < 0) {
    return absl::InvalidArgumentError("tolerance_m must be >= 0");
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<double> DeviationColorRangeM(const GridSource& deviation,
                                            const MapRenderOptions& options) {
  if (options.deviation_range_mm) return *options.deviation_range_mm / 1000.0;
  absl::StatusOr<QuantileHistogram> magnitudes = HistogramOf(
      deviation, kHistogramBinM, [](float d) { return std::abs(static_cast<double>(d)); });
  if (!magnitudes.ok()) return magnitudes.status();
  if (magnitudes->count() == 0) return 0.001;
  const double r = magnitudes->Quantile(options.deviation_percentile);
  return r > 0 ? r : 0.001;
}

absl::StatusOr<std::pair<double, double>> HeightColorRange(const GridSource& heights,
                                                           double low_quantile,
                                                           double high_quantile) {
  if (!(0 <= low_quantile && low_quantile <= high_quantile && high_quantile <= 1)) {
    return absl::InvalidArgumentError("need 0 <= low_quantile <= high_quantile <= 1");
  }
  absl::StatusOr<QuantileHistogram> histogram =
      HistogramOf(heights, kHistogramBinM, [](float z) { return static_cast<double>(z); });
  if (!histogram.ok()) return histogram.status();
  if (histogram->count() == 0) return std::pair{0.0, 1.0};
  const double low = histogram->Quantile(low_quantile);
  const double high = histogram->Quantile(high_quantile);
  return std::pair{low, high > low ? high : low + 0.001};
}

absl::StatusOr<std::string> RenderHeightMap(const GridSource& heights,
                                            const MapRenderOptions& options) {
  if (absl::Status status = ValidateOptions(heights.frame(), options); !status.ok()) return status;
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  if (!options.min_height_m || !options.max_height_m) {
    absl::Status status = ForEachValidCell(heights, [&](float z) {
      low = std::min<double>(low, z);
      high = std::max<double>(high, z);
    });
    if (!status.ok()) return status;
  }
  if (!std::isfinite(low)) low = high = 0;
  if (options.min_height_m) low = *options.min_height_m;
  if (options.max_height_m) high = *options.max_height_m;
  if (!(high > low)) {
    const double mid = 0.5 * (low + high);
    low = mid - 0.001;
    high = mid + 0.001;
  }
  return RenderGridMap(heights, options, {"height mm", low * 1000.0, high * 1000.0},
                       [&](const float* cells, size_t stride, int cols, int rows) {
                         double sum = 0;
                         int count = 0;
                         for (int row = 0; row < rows; ++row) {
                           for (int col = 0; col < cols; ++col) {
                             const float z = cells[row * stride + col];
                             if (!std::isfinite(z)) continue;
                             sum += z;
                             ++count;
                           }
                         }
                         return count == 0 ? options.no_data_rgb
                                           : CoolToWarm((sum / count - low) / (high - low));
                       });
}

absl::StatusOr<std::string> RenderDeviationMap(const GridSource& deviation,
                                               const MapRenderOptions& options) {
  if (absl::Status status = ValidateOptions(deviation.frame(), options); !status.ok()) {
    return status;
  }
  const absl::StatusOr<double> range = DeviationColorRangeM(deviation, options);
  if (!range.ok()) return range.status();
  const double r = *range;
  return RenderGridMap(deviation, options, {"deviation mm", -r * 1000.0, r * 1000.0},
                       [&](const float* cells, size_t stride, int cols, int rows) {
                         double worst = 0;
                         bool any = false;
                         for (int row = 0; row < rows; ++row) {
                           for (int col = 0; col < cols; ++col) {
                             const float d = cells[row * stride + col];
                             if (!std::isfinite(d)) continue;
                             if (!any || std::abs(d) > std::abs(worst)) worst = d;
                             any = true;
                           }
                         }
                         return any ? CoolToWarm(0.5 + 0.5 * worst / r) : options.no_data_rgb;
                       });
}

absl::StatusOr<std::string> RenderAnalysisMap(const GridSource& deviation,
                                              const std::vector<DeviationRegion>& regions,
                                              const MapRenderOptions& options) {
  if (absl::Status status = ValidateOptions(deviation.frame(), options); !status.ok()) {
    return status;
  }
  const MapLayout layout = PlanMapLayout(deviation.frame(), options);
  constexpr std::array<uint8_t, 3> kWithin = {255, 255, 255};
  absl::StatusOr<Canvas> canvas =
      DrawGridMap(deviation, layout, [&](const float* cells, size_t stride, int cols, int rows) {
        bool any = false;
        for (int row = 0; row < rows; ++row) {
          for (int col = 0; col < cols; ++col) {
            const float d = cells[row * stride + col];
            if (!std::isfinite(d)) continue;
            any = true;
            if (std::abs(static_cast<double>(d)) > options.tolerance_m) {
              return options.out_of_tolerance_rgb;
            }
          }
        }
        return any ? kWithin : options.no_data_rgb;
      });
  if (!canvas.ok()) return canvas.status();

  std::vector<RegionBox> boxes;
  boxes.reserve(regions.size());
  for (const DeviationRegion& region : regions) {
    const CellBox& box = region.box;
    boxes.push_back(
        {{box.min_col, box.min_row, box.max_col - box.min_col + 1, box.max_row - box.min_row + 1},
         absl::StrCat(region.id)});
  }
  DrawRegionBoxes(*canvas, layout, boxes, options.region_box_rgb);

  if (options.legend) {
    const std::string tolerance = absl::StrFormat("%.1f mm", options.tolerance_m * 1000.0);
    DrawSwatchLegend(*canvas, layout, "|deviation|",
                     {{kWithin, false, absl::StrCat("<= ", tolerance)},
                      {options.out_of_tolerance_rgb, false, absl::StrCat("> ", tolerance)},
                      {options.no_data_rgb, false, "no data"},
                      {options.region_box_rgb, true, "region"}});
  }
  DrawScaleBar(*canvas, layout, options, MetresPerPixel(deviation.frame(), layout));
  return canvas->EncodePng();
}

}  // namespace scanforge
