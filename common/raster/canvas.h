#ifndef SCANFORGE_COMMON_RASTER_CANVAS_H_
#define SCANFORGE_COMMON_RASTER_CANVAS_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace cv {
class Mat;
}

namespace scanforge {

// An 8-bit RGB image that maps are drawn on, white until drawn on, encoded as PNG. Coordinates are
// pixels, origin top-left; whatever falls outside the canvas is clipped. The drawing is OpenCV's,
// kept out of this header so that users of the rasters do not compile against it.
class Canvas {
 public:
  // Rectangle() thickness for a filled rectangle.
  static constexpr int kFilled = -1;

  Canvas(int width, int height);
  ~Canvas();
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;

  int width() const { return width_; }
  int height() const { return height_; }

  // Per pixel of a map, hence inline. 0 <= x < width(), 0 <= y < height().
  void SetPixel(int x, int y, const std::array<uint8_t, 3>& rgb) {
    uint8_t* bgr = data_ + static_cast<size_t>(y) * step_ + 3 * static_cast<size_t>(x);
    bgr[0] = rgb[2];
    bgr[1] = rgb[1];
    bgr[2] = rgb[0];
  }

  // The pixels [x, x + width) × [y, y + height) as a canvas of their own that draws on these
  // pixels, so that what is drawn there is clipped to them (a map's boxes stay off its legend).
  Canvas Crop(int x, int y, int width, int height);

  void Line(int x0, int y0, int x1, int y1, const std::array<uint8_t, 3>& rgb);
  // The rectangle with corners (x0, y0) and (x1, y1), both on its outline; its edges `thickness`
  // pixels wide, or kFilled.
  void Rectangle(int x0, int y0, int x1, int y1, const std::array<uint8_t, 3>& rgb,
                 int thickness = 1);
  // `text` in the one font every map uses, its baseline starting at (x, y).
  void Text(const std::string& text, int x, int y, const std::array<uint8_t, 3>& rgb);
  // How far `text` rises above its baseline in that font.
  static int TextHeight(const std::string& text);

  absl::StatusOr<std::string> EncodePng() const;

 private:
  explicit Canvas(std::unique_ptr<cv::Mat> pixels);

  std::unique_ptr<cv::Mat> pixels_;  // CV_8UC3 in OpenCV's BGR order
  uint8_t* data_;
  size_t step_;  // bytes a row
  int width_;
  int height_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_CANVAS_H_
