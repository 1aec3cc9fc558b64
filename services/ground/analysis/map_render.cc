#include "services/ground/analysis/map_render.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "services/ground/color_scale.h"

namespace scanforge {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.4;
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);

cv::Vec3b Bgr(const std::array<uint8_t, 3>& rgb) { return cv::Vec3b(rgb[2], rgb[1], rgb[0]); }
cv::Scalar BgrScalar(const std::array<uint8_t, 3>& rgb) {
  return cv::Scalar(rgb[2], rgb[1], rgb[0]);
}

// Rows a pass reads at once: a 100 m wide floor at 1 cm is 10 MB a band.
constexpr int kBandRows = 256;
// The histogram behind the quantiles: 0.01 mm is far below what a colour scale shows, and 2^20
// bins of 8 bytes keep it at 8 MB however the values spread.
constexpr double kHistogramBinM = 1e-5;
constexpr int64_t kMaxHistogramBins = int64_t{1} << 20;

absl::Status ValidateOptions(const GridFrame& frame, const MapRenderOptions& options) {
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

// Reads `source` south to north in bands of `band_rows` rows (the last may be shorter) and calls
// visit(row0, rows, cells) with each band's cells, row-major.
template <typename Visit>
absl::Status ForEachBand(const GridSource& source, int band_rows, Visit&& visit) {
  const GridFrame& frame = source.frame();
  if (frame.width <= 0 || frame.height <= 0) return absl::OkStatus();
  std::vector<float> band(static_cast<size_t>(frame.width) * std::min(band_rows, frame.height));
  for (int row0 = 0; row0 < frame.height;) {
    const int rows = std::min(band_rows, frame.height - row0);
    if (absl::Status s = source.Read(0, row0, frame.width, rows, band.data()); !s.ok()) return s;
    visit(row0, rows, band.data());
    row0 += rows;
  }
  return absl::OkStatus();
}

// Calls visit(value) for every cell of `source` with data.
template <typename Visit>
absl::Status ForEachValidCell(const GridSource& source, Visit&& visit) {
  return ForEachBand(source, kBandRows, [&](int, int rows, const float* cells) {
    const size_t count = static_cast<size_t>(rows) * source.frame().width;
    for (size_t i = 0; i < count; ++i) {
      if (std::isfinite(cells[i])) visit(cells[i]);
    }
  });
}

// Calls visit(x, y, cells, stride, cols, rows) for every map pixel with the block of cells it
// covers: `rows` rows of `cols` cells, row r at cells + r * stride. The bands are whole pixel rows,
// so every block is aggregated from one read and in the same order as from the whole grid.
template <typename Visit>
absl::Status ForEachPixel(const GridSource& source, const MapLayout& layout, Visit&& visit) {
  const GridFrame& frame = source.frame();
  const int64_t cpp = layout.cells_per_pixel;
  const int band_rows =
      static_cast<int>(std::min<int64_t>(frame.height, (kBandRows + cpp - 1) / cpp * cpp));
  const size_t stride = static_cast<size_t>(frame.width);
  return ForEachBand(source, band_rows, [&](int row0, int rows, const float* cells) {
    for (int64_t r = 0; r < rows; r += cpp) {
      const int y = layout.map_height_px - 1 - static_cast<int>((row0 + r) / cpp);
      const int block_rows = static_cast<int>(std::min<int64_t>(cpp, rows - r));
      const float* band_row = cells + static_cast<size_t>(r) * stride;
      for (int x = 0; x < layout.map_width_px; ++x) {
        const int64_t col0 = x * cpp;
        const int block_cols = static_cast<int>(std::min<int64_t>(cpp, frame.width - col0));
        visit(x, y, band_row + col0, stride, block_cols, block_rows);
      }
    }
  });
}

// Counts of values in bins of one width, aligned to the first value added (so that the bin
// indices stay small whatever the values' magnitude). The bins span at most kMaxHistogramBins;
// where the values would span more, the width doubles, each bin merging with its neighbour.
class Histogram {
 public:
  void Add(double value) {
    if (count_ == 0) {
      origin_ = value;
      counts_.assign(1, 0);
    }
    double bin = std::floor((value - origin_) / width_);
    while (std::max(bin, static_cast<double>(last())) -
               std::min(bin, static_cast<double>(first_)) >=
           kMaxHistogramBins) {
      Coarsen();
      bin = std::floor((value - origin_) / width_);
    }
    const int64_t index = static_cast<int64_t>(bin);
    if (index < first_) {
      counts_.insert(counts_.begin(), first_ - index, 0);
      first_ = index;
    } else if (index - first_ >= static_cast<int64_t>(counts_.size())) {
      counts_.resize(index - first_ + 1, 0);
    }
    ++counts_[index - first_];
    ++count_;
  }

  int64_t count() const { return count_; }

  // The value of rank floor(q × (count − 1)) to within one bin: the lower edge of its bin.
  // count() > 0.
  double Quantile(double q) const {
    const auto rank = static_cast<int64_t>(std::floor(q * static_cast<double>(count_ - 1)));
    size_t i = 0;
    int64_t seen = counts_[0];
    while (seen <= rank) seen += counts_[++i];
    return origin_ + static_cast<double>(first_ + static_cast<int64_t>(i)) * width_;
  }

 private:
  int64_t last() const { return first_ + static_cast<int64_t>(counts_.size()) - 1; }

  // Bin b of the doubled width covers bins 2b and 2b + 1 (>> floors negative indices too).
  void Coarsen() {
    const int64_t first = first_ >> 1;
    std::deque<int64_t> merged(static_cast<size_t>((last() >> 1) - first + 1), 0);
    for (size_t i = 0; i < counts_.size(); ++i) {
      merged[static_cast<size_t>(((first_ + static_cast<int64_t>(i)) >> 1) - first)] += counts_[i];
    }
    counts_.swap(merged);
    first_ = first;
    width_ *= 2;
  }

  double origin_ = 0;
  double width_ = kHistogramBinM;
  int64_t first_ = 0;  // the index of counts_[0]; bin b covers [origin_ + b w, origin_ + (b + 1) w)
  std::deque<int64_t> counts_;
  int64_t count_ = 0;
};

// The histogram of transform(value) over the cells of `source` with data.
template <typename Transform>
absl::StatusOr<Histogram> HistogramOf(const GridSource& source, Transform transform) {
  Histogram histogram;
  if (absl::Status s = ForEachValidCell(source, [&](float v) { histogram.Add(transform(v)); });
      !s.ok()) {
    return s;
  }
  return histogram;
}

// A 1-2-5 step near `raw`.
double NiceStep(double raw) {
  if (!(raw > 0) || !std::isfinite(raw)) return 1;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double nice = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  return nice * magnitude;
}

// The largest 1-2-5 value not above `value` (> 0).
double RoundDown125(double value) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(value)));
  const double f = value / magnitude;
  return (f >= 5 ? 5 : f >= 2 ? 2 : 1) * magnitude;
}

std::string FormatTick(double value, double step) {
  if (std::abs(value) < step * 1e-6) value = 0;
  if (step >= 1) return absl::StrFormat("%.0f", value);
  if (step >= 0.1) return absl::StrFormat("%.1f", value);
  return absl::StrFormat("%.2f", value);
}

// The panel right of the map: a vertical colour bar (top = high) with ticks in mm.
void DrawColorLegend(cv::Mat& image, const MapLayout& layout, const MapRenderOptions& options,
                     double low_m, double high_m, const std::string& title) {
  const int legend_height = image.rows - (options.scale_bar ? options.scale_bar_height_px : 0);
  const int x0 = layout.legend_x_px + 10;
  const int x1 = x0 + 18;
  const int top = 24;
  const int bottom = legend_height - 12;
  if (bottom - top < 10) return;
  cv::putText(image, title, cv::Point(layout.legend_x_px + 6, 14), kFont, kFontScale, kBlack, 1,
              cv::LINE_AA);
  for (int y = top; y <= bottom; ++y) {
    const double t = 1.0 - static_cast<double>(y - top) / (bottom - top);
    const auto rgb = CoolToWarm(t);
    cv::line(image, cv::Point(x0, y), cv::Point(x1, y), BgrScalar(rgb));
  }
  cv::rectangle(image, cv::Point(x0 - 1, top - 1), cv::Point(x1 + 1, bottom + 1), kBlack);
  const double low_mm = low_m * 1000.0;
  const double high_mm = high_m * 1000.0;
  const double span = high_mm - low_mm;
  if (!(span > 0)) return;
  const int max_ticks = std::max(2, (bottom - top) / 24);
  const double step = NiceStep(span / std::min(max_ticks, 6));
  for (double v = std::ceil(low_mm / step - 1e-9) * step; v <= high_mm + step * 1e-9; v += step) {
    const int y = top + static_cast<int>(std::lround((high_mm - v) / span * (bottom - top)));
    cv::line(image, cv::Point(x1 + 1, y), cv::Point(x1 + 5, y), kBlack);
    cv::putText(image, FormatTick(v, step), cv::Point(x1 + 8, y + 4), kFont, kFontScale, kBlack, 1,
                cv::LINE_AA);
  }
}

// The band below the map: a bar of a round number of metres, at most 40 % of the image wide.
void DrawScaleBar(cv::Mat& image, const MapLayout& layout, const MapRenderOptions& options,
                  double metres_per_pixel) {
  if (!options.scale_bar) return;
  const int band_top = image.rows - options.scale_bar_height_px;
  const double max_metres = 0.4 * std::max(layout.map_width_px, 40) * metres_per_pixel;
  const double metres = RoundDown125(max_metres);
  const int length = std::max(1, static_cast<int>(std::lround(metres / metres_per_pixel)));
  const int x0 = 10;
  const int y = band_top + options.scale_bar_height_px / 2 + 4;
  cv::rectangle(image, cv::Point(x0, y - 4), cv::Point(x0 + length, y), kBlack, cv::FILLED);
  const std::string label =
      metres >= 1 ? absl::StrFormat("%g m", metres) : absl::StrFormat("%g cm", metres * 100);
  cv::putText(image, label, cv::Point(x0 + length + 6, y), kFont, kFontScale, kBlack, 1,
              cv::LINE_AA);
}

absl::StatusOr<std::string> Encode(const cv::Mat& image) {
  std::vector<uchar> buffer;
  if (!cv::imencode(".png", image, buffer)) {
    return absl::InternalError("PNG encoding failed");
  }
  return std::string(buffer.begin(), buffer.end());
}

cv::Mat BlankImage(const MapLayout& layout) {
  return cv::Mat(layout.image_height_px, layout.image_width_px, CV_8UC3, kWhite);
}

double MetresPerPixel(const GridFrame& frame, const MapLayout& layout) {
  return frame.resolution * layout.cells_per_pixel;
}

}  // namespace

MapLayout PlanMapLayout(const GridFrame& frame, const MapRenderOptions& options) {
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

absl::StatusOr<double> DeviationColorRangeM(const GridSource& deviation,
                                            const MapRenderOptions& options) {
  if (options.deviation_range_mm) return *options.deviation_range_mm / 1000.0;
  absl::StatusOr<Histogram> magnitudes =
      HistogramOf(deviation, [](float d) { return std::abs(static_cast<double>(d)); });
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
  absl::StatusOr<Histogram> histogram =
      HistogramOf(heights, [](float z) { return static_cast<double>(z); });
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
  const MapLayout layout = PlanMapLayout(heights.frame(), options);
  cv::Mat image = BlankImage(layout);
  const cv::Vec3b no_data = Bgr(options.no_data_rgb);
  absl::Status status = ForEachPixel(
      heights, layout, [&](int x, int y, const float* cells, size_t stride, int cols, int rows) {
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
        image.at<cv::Vec3b>(y, x) =
            count == 0 ? no_data : Bgr(CoolToWarm((sum / count - low) / (high - low)));
      });
  if (!status.ok()) return status;
  if (options.legend) DrawColorLegend(image, layout, options, low, high, "height mm");
  DrawScaleBar(image, layout, options, MetresPerPixel(heights.frame(), layout));
  return Encode(image);
}

absl::StatusOr<std::string> RenderDeviationMap(const GridSource& deviation,
                                               const MapRenderOptions& options) {
  if (absl::Status status = ValidateOptions(deviation.frame(), options); !status.ok()) {
    return status;
  }
  const absl::StatusOr<double> range = DeviationColorRangeM(deviation, options);
  if (!range.ok()) return range.status();
  const double r = *range;
  const MapLayout layout = PlanMapLayout(deviation.frame(), options);
  cv::Mat image = BlankImage(layout);
  const cv::Vec3b no_data = Bgr(options.no_data_rgb);
  absl::Status status = ForEachPixel(
      deviation, layout, [&](int x, int y, const float* cells, size_t stride, int cols, int rows) {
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
        image.at<cv::Vec3b>(y, x) = any ? Bgr(CoolToWarm(0.5 + 0.5 * worst / r)) : no_data;
      });
  if (!status.ok()) return status;
  if (options.legend) DrawColorLegend(image, layout, options, -r, r, "deviation mm");
  DrawScaleBar(image, layout, options, MetresPerPixel(deviation.frame(), layout));
  return Encode(image);
}

absl::StatusOr<std::string> RenderAnalysisMap(const GridSource& deviation,
                                              const std::vector<DeviationRegion>& regions,
                                              const MapRenderOptions& options) {
  if (absl::Status status = ValidateOptions(deviation.frame(), options); !status.ok()) {
    return status;
  }
  const MapLayout layout = PlanMapLayout(deviation.frame(), options);
  cv::Mat image = BlankImage(layout);
  const cv::Vec3b no_data = Bgr(options.no_data_rgb);
  const cv::Vec3b outside = Bgr(options.out_of_tolerance_rgb);
  const cv::Vec3b within(255, 255, 255);
  absl::Status status = ForEachPixel(
      deviation, layout, [&](int x, int y, const float* cells, size_t stride, int cols, int rows) {
        bool any = false;
        bool out = false;
        for (int row = 0; row < rows && !out; ++row) {
          for (int col = 0; col < cols; ++col) {
            const float d = cells[row * stride + col];
            if (!std::isfinite(d)) continue;
            any = true;
            if (std::abs(static_cast<double>(d)) > options.tolerance_m) {
              out = true;
              break;
            }
          }
        }
        image.at<cv::Vec3b>(y, x) = out ? outside : any ? within : no_data;
      });
  if (!status.ok()) return status;

  const cv::Scalar box_colour = BgrScalar(options.region_box_rgb);
  const int thickness = std::max(1, std::min(layout.map_width_px, layout.map_height_px) / 500);
  cv::Mat map = image(cv::Rect(0, 0, layout.map_width_px, layout.map_height_px));
  for (const DeviationRegion& region : regions) {
    int left, top, right, bottom;
    CellToPixel(layout, region.box.min_col, region.box.max_row, &left, &top);
    CellToPixel(layout, region.box.max_col, region.box.min_row, &right, &bottom);
    for (int i = 1; i <= thickness; ++i) {
      cv::rectangle(map, cv::Point(left - i, top - i), cv::Point(right + i, bottom + i),
                    box_colour);
    }
    const std::string label = absl::StrCat(region.id);
    int baseline = 0;
    const cv::Size text = cv::getTextSize(label, kFont, kFontScale, 1, &baseline);
    int text_y = top - thickness - 3;
    if (text_y - text.height < 0) text_y = bottom + thickness + 3 + text.height;
    cv::putText(map, label, cv::Point(std::max(0, left - thickness), text_y), kFont, kFontScale,
                box_colour, 1, cv::LINE_AA);
  }

  if (options.legend) {
    const int x = layout.legend_x_px + 8;
    auto swatch = [&](int y, const cv::Scalar& fill, bool outline_only, const std::string& text) {
      if (outline_only) {
        cv::rectangle(image, cv::Point(x, y - 10), cv::Point(x + 14, y), fill, 2);
      } else {
        cv::rectangle(image, cv::Point(x, y - 10), cv::Point(x + 14, y), fill, cv::FILLED);
        cv::rectangle(image, cv::Point(x, y - 10), cv::Point(x + 14, y), kBlack);
      }
      cv::putText(image, text, cv::Point(x + 20, y), kFont, kFontScale, kBlack, 1, cv::LINE_AA);
    };
    const std::string tolerance = absl::StrFormat("%.1f mm", options.tolerance_m * 1000.0);
    cv::putText(image, "|deviation|", cv::Point(x - 2, 14), kFont, kFontScale, kBlack, 1,
                cv::LINE_AA);
    swatch(36, kWhite, false, absl::StrCat("<= ", tolerance));
    swatch(56, BgrScalar(options.out_of_tolerance_rgb), false, absl::StrCat("> ", tolerance));
    swatch(76, BgrScalar(options.no_data_rgb), false, "no data");
    swatch(96, box_colour, true, "region");
  }
  DrawScaleBar(image, layout, options, MetresPerPixel(deviation.frame(), layout));
  return Encode(image);
}

}  // namespace scanforge
