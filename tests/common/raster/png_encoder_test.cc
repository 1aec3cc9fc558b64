#include "common/raster/png_encoder.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace scanforge {
namespace {

// Decoded by OpenCV's codecs (libpng behind another front end): an independent reader.
cv::Mat Decode(const std::string& png, int flags) {
  const cv::Mat bytes(1, static_cast<int>(png.size()), CV_8U, const_cast<char*>(png.data()));
  return cv::imdecode(bytes, flags);
}

// A 7 x 5 crop at (2, 1) of a 12 x 8 image of 3-byte pixels whose bytes say where they are.
struct CroppedImage {
  static constexpr int kWidth = 12, kHeight = 8, kX = 2, kY = 1, kCropWidth = 7, kCropHeight = 5;
  std::vector<uint8_t> bytes = std::vector<uint8_t>(kWidth * kHeight * 3);
  CroppedImage() {
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        uint8_t* p = &bytes[(y * kWidth + x) * 3];
        p[0] = static_cast<uint8_t>(10 * x);
        p[1] = static_cast<uint8_t>(20 * y);
        p[2] = static_cast<uint8_t>(200 + x + y);
      }
    }
  }
  PngPixels Crop(PngPixels::Order order) const {
    return PngPixels{.width = kCropWidth,
                     .height = kCropHeight,
                     .order = order,
                     .stride = kWidth * 3,
                     .data = bytes.data() + (kY * kWidth + kX) * 3};
  }
};

TEST(PngEncoderTest, ACropInBgrOrderDecodesToItsPixels) {
  const CroppedImage image;
  absl::StatusOr<std::string> png = EncodePng(image.Crop(PngPixels::Order::kBgr));
  ASSERT_TRUE(png.ok()) << png.status();
  const cv::Mat decoded = Decode(*png, cv::IMREAD_COLOR);  // BGR, as the pixels were
  ASSERT_EQ(decoded.cols, CroppedImage::kCropWidth);
  ASSERT_EQ(decoded.rows, CroppedImage::kCropHeight);
  for (int y = 0; y < decoded.rows; ++y) {
    for (int x = 0; x < decoded.cols; ++x) {
      const cv::Vec3b bgr = decoded.at<cv::Vec3b>(y, x);
      const int sx = x + CroppedImage::kX, sy = y + CroppedImage::kY;
      EXPECT_EQ(bgr[0], 10 * sx);
      EXPECT_EQ(bgr[1], 20 * sy);
      EXPECT_EQ(bgr[2], 200 + sx + sy);
    }
  }
}

TEST(PngEncoderTest, RgbOrderIsWrittenAsGiven) {
  const CroppedImage image;
  absl::StatusOr<std::string> png = EncodePng(image.Crop(PngPixels::Order::kRgb));
  ASSERT_TRUE(png.ok()) << png.status();
  const cv::Mat decoded = Decode(*png, cv::IMREAD_COLOR);
  ASSERT_EQ(decoded.cols, CroppedImage::kCropWidth);
  // OpenCV hands out BGR: the file's first byte (red) comes back last.
  const cv::Vec3b bgr = decoded.at<cv::Vec3b>(0, 0);
  EXPECT_EQ(bgr[2], 10 * CroppedImage::kX);
  EXPECT_EQ(bgr[0], 200 + CroppedImage::kX + CroppedImage::kY);
}

TEST(PngEncoderTest, RgbaKeepsItsAlphaAtEveryLevel) {
  std::vector<uint8_t> rgba(4 * 3 * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<uint8_t>(i * 7);
  for (const PngEncoderOptions options :
       {PngEncoderOptions{.compression_level = 0, .run_length = false},
        PngEncoderOptions{.compression_level = 9, .run_length = true}}) {
    absl::StatusOr<std::string> png = EncodePng(PngPixels{.width = 4,
                                                          .height = 3,
                                                          .order = PngPixels::Order::kRgba,
                                                          .stride = 16,
                                                          .data = rgba.data()},
                                                options);
    ASSERT_TRUE(png.ok()) << png.status();
    const cv::Mat decoded = Decode(*png, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(decoded.channels(), 4);
    const cv::Vec4b last = decoded.at<cv::Vec4b>(2, 3);  // BGRA
    const size_t at = (2 * 4 + 3) * 4;
    EXPECT_EQ(last[3], rgba[at + 3]);
    EXPECT_EQ(last[2], rgba[at]);
  }
}

TEST(PngEncoderTest, BadShapesAndLevelsAreInvalidArguments) {
  const std::vector<uint8_t> pixels(30);
  EXPECT_EQ(EncodePng(PngPixels{.width = 10, .height = 1, .stride = 29, .data = pixels.data()})
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(EncodePng(PngPixels{.width = 0, .height = 1, .stride = 30, .data = pixels.data()})
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(
      EncodePng(PngPixels{.width = 10, .height = 1, .stride = 30, .data = nullptr}).status().code(),
      absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(EncodePng(PngPixels{.width = 10, .height = 1, .stride = 30, .data = pixels.data()},
                      PngEncoderOptions{.compression_level = 10})
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace scanforge
