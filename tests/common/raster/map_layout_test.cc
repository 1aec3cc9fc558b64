#include "common/raster/map_layout.h"

#include <gtest/gtest.h>

namespace scanforge {
namespace {

GridFrame Frame(int width, int height) {
  return {.origin_x = 2, .origin_y = 3, .resolution = 0.01, .width = width, .height = height};
}

TEST(MapLayoutTest, SizesDownsamplingAndCap) {
  MapLayoutOptions options;
  MapLayout layout = PlanMapLayout(Frame(200, 100), options);
  EXPECT_EQ(layout.cells_per_pixel, 1);
  EXPECT_EQ(layout.map_width_px, 200);
  EXPECT_EQ(layout.map_height_px, 100);
  EXPECT_EQ(layout.legend_x_px, 200);
  EXPECT_EQ(layout.image_width_px, 200 + 120);
  EXPECT_EQ(layout.image_height_px, 240 + 40);

  options.cells_per_pixel = 3;
  layout = PlanMapLayout(Frame(200, 100), options);
  EXPECT_EQ(layout.map_width_px, 67);
  EXPECT_EQ(layout.map_height_px, 34);

  options.cells_per_pixel = 1;
  options.max_map_pixels = 64;
  options.legend = false;
  options.scale_bar = false;
  layout = PlanMapLayout(Frame(1000, 300), options);
  EXPECT_EQ(layout.cells_per_pixel, 16);
  EXPECT_EQ(layout.map_width_px, 63);
  EXPECT_EQ(layout.map_height_px, 19);
  EXPECT_EQ(layout.image_width_px, 63);
  EXPECT_EQ(layout.image_height_px, 19);
}

TEST(MapLayoutTest, NorthIsUp) {
  MapLayoutOptions options;
  options.cells_per_pixel = 2;
  const MapLayout layout = PlanMapLayout(Frame(9, 7), options);
  int x, y;
  CellToPixel(layout, 0, 0, &x, &y);
  EXPECT_EQ(x, 0);
  EXPECT_EQ(y, 3);
  CellToPixel(layout, 8, 6, &x, &y);
  EXPECT_EQ(x, 4);
  EXPECT_EQ(y, 0);
}

TEST(MapLayoutTest, RejectsEmptyGridsAndPanelsTooSmall) {
  EXPECT_TRUE(ValidateMapLayoutOptions(Frame(4, 4), {}).ok());
  EXPECT_FALSE(ValidateMapLayoutOptions(Frame(0, 4), {}).ok());
  GridFrame flat = Frame(4, 4);
  flat.resolution = 0;
  EXPECT_FALSE(ValidateMapLayoutOptions(flat, {}).ok());
  MapLayoutOptions options;
  options.legend_width_px = 59;
  EXPECT_FALSE(ValidateMapLayoutOptions(Frame(4, 4), options).ok());
  options.legend = false;
  EXPECT_TRUE(ValidateMapLayoutOptions(Frame(4, 4), options).ok());
  options.scale_bar_height_px = 19;
  EXPECT_FALSE(ValidateMapLayoutOptions(Frame(4, 4), options).ok());
}

}  // namespace
}  // namespace scanforge
