#include "common/raster/canvas.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "common/raster/png_encoder.h"

namespace scanforge {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.4;

static_assert(Canvas::kFilled == cv::FILLED);

cv::Scalar Bgr(const std::array<uint8_t, 3>& rgb) { return cv::Scalar(rgb[2], rgb[1], rgb[0]); }

}  // namespace

Canvas::Canvas(int width, int height)
    : Canvas(std::make_unique<cv::Mat>(height, width, CV_8UC3, cv::Scalar(255, 255, 255))) {}

Canvas::Canvas(std::unique_ptr<cv::Mat> pixels)
    : pixels_(std::move(pixels)),
      data_(pixels_->data),
      step_(pixels_->step[0]),
      width_(pixels_->cols),
      height_(pixels_->rows) {}

Canvas::~Canvas() = default;
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;

Canvas Canvas::Crop(int x, int y, int width, int height) {
  return Canvas(std::make_unique<cv::Mat>((*pixels_)(cv::Rect(x, y, width, height))));
}

void Canvas::Line(int x0, int y0, int x1, int y1, const std::array<uint8_t, 3>& rgb) {
  cv::line(*pixels_, cv::Point(x0, y0), cv::Point(x1, y1), Bgr(rgb));
}

void Canvas::Rectangle(int x0, int y0, int x1, int y1, const std::array<uint8_t, 3>& rgb,
                       int thickness) {
  cv::rectangle(*pixels_, cv::Point(x0, y0), cv::Point(x1, y1), Bgr(rgb), thickness);
}

void Canvas::Text(const std::string& text, int x, int y, const std::array<uint8_t, 3>& rgb) {
  cv::putText(*pixels_, text, cv::Point(x, y), kFont, kFontScale, Bgr(rgb), 1, cv::LINE_AA);
}

int Canvas::TextHeight(const std::string& text) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, kFontScale, 1, &baseline).height;
}

absl::StatusOr<std::string> Canvas::EncodePng() const {
  return scanforge::EncodePng(PngPixels{.width = width_,
                                        .height = height_,
                                        .order = PngPixels::Order::kBgr,
                                        .stride = step_,
                                        .data = data_});
}

}  // namespace scanforge
