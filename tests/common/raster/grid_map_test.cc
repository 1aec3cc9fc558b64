#include "common/raster/grid_map.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "common/raster/color_scale.h"
#include "common/raster/region_boxes.h"

namespace scanforge {
namespace {

constexpr std::array<uint8_t, 3> kGrey = {220, 220, 220};

// 100 × 60 cells, 0 in the west half and 1 in the east half, the top-left cell without data.
HeightGrid TwoHalves() {
  GridFrame frame;
  frame.resolution = 0.05;
  frame.width = 100;
  frame.height = 60;
  HeightGrid grid(frame);
  for (int row = 0; row < 60; ++row) {
    for (int col = 0; col < 100; ++col) grid.at(col, row) = col < 50 ? 0.0f : 1.0f;
  }
  grid.at(0, 59) = HeightGrid::kNoData;
  return grid;
}

// The first cell's value on CoolToWarm over [0, 1], grey without data.
std::array<uint8_t, 3> FirstCell(const float* cells, size_t, int, int) {
  return std::isfinite(cells[0]) ? CoolToWarm(cells[0]) : kGrey;
}

cv::Mat Decode(const absl::StatusOr<std::string>& png) {
  EXPECT_TRUE(png.ok()) << png.status();
  if (!png.ok()) return cv::Mat();
  const cv::Mat bytes(1, static_cast<int>(png->size()), CV_8U, const_cast<char*>(png->data()));
  return cv::imdecode(bytes, cv::IMREAD_COLOR);
}

std::array<uint8_t, 3> At(const cv::Mat& image, int x, int y) {
  const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
  return {bgr[2], bgr[1], bgr[0]};
}

TEST(RenderGridMapTest, ColoursEveryPixelAndAddsLegendAndScaleBar) {
  const HeightGrid grid = TwoHalves();
  const cv::Mat image =
      Decode(RenderGridMap(InMemoryGridSource(grid), {}, {"value", 0, 1}, FirstCell));
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 100 + 120);
  EXPECT_EQ(image.rows, 240 + 40);
  EXPECT_EQ(At(image, 0, 0), kGrey);
  EXPECT_EQ(At(image, 10, 30), CoolToWarm(0));
  EXPECT_EQ(At(image, 90, 30), CoolToWarm(1));
  // The legend's bar: the top of the scale at the top.
  EXPECT_EQ(At(image, 100 + 19, 24), CoolToWarm(1));
  // The scale bar is black; below the map and left of the bar, white.
  EXPECT_EQ(At(image, 12, 240 + 22), (std::array<uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(At(image, 5, 120), (std::array<uint8_t, 3>{255, 255, 255}));
}

TEST(RenderGridMapTest, RejectsAnEmptyGrid) {
  const HeightGrid empty;
  EXPECT_EQ(
      RenderGridMap(InMemoryGridSource(empty), {}, {"value", 0, 1}, FirstCell).status().code(),
      absl::StatusCode::kInvalidArgument);
}

TEST(DrawRegionBoxesTest, BoxesRunJustOutsideTheirCellsAndStayOffTheLegend) {
  const HeightGrid grid = TwoHalves();
  const MapLayout layout = PlanMapLayout(grid.frame(), {});
  absl::StatusOr<Canvas> canvas = DrawGridMap(InMemoryGridSource(grid), layout, FirstCell);
  ASSERT_TRUE(canvas.ok()) << canvas.status();
  constexpr std::array<uint8_t, 3> kRed = {255, 0, 0};
  // Cells 20..29 × 10..19, and a box against the east edge that would reach into the legend.
  DrawRegionBoxes(*canvas, layout, {{{20, 10, 10, 10}, "1"}, {{95, 30, 5, 5}, "2"}}, kRed);
  const cv::Mat image = Decode(canvas->EncodePng());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(At(image, 19, 49 - 10 + 1), kRed);  // west edge, one pixel outside column 20
  EXPECT_EQ(At(image, 30, 45), kRed);
  EXPECT_EQ(At(image, 25, 59 - 19 - 1), kRed);  // north edge, one pixel above row 19
  EXPECT_EQ(At(image, 25, 59 - 10 + 1), kRed);
  EXPECT_EQ(At(image, 25, 45), CoolToWarm(0));
  for (int y = 20; y < 40; ++y) EXPECT_EQ(At(image, 100, y)[1], 255) << y;
}

}  // namespace
}  // namespace scanforge
