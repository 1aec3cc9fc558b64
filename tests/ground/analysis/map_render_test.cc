#include "services/ground/analysis/map_render.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/raster/color_scale.h"
#include "common/raster/grid_file.h"
#include "tests/testing/grid_sources.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

GridFrame Frame(int width, int height) {
  GridFrame frame;
  frame.origin_x = 2;
  frame.origin_y = 3;
  frame.resolution = 0.01;
  frame.width = width;
  frame.height = height;
  return frame;
}

cv::Mat Decode(const absl::StatusOr<std::string>& png) {
  EXPECT_TRUE(png.ok()) << png.status();
  if (!png.ok()) return cv::Mat();
  const cv::Mat bytes(1, static_cast<int>(png->size()), CV_8U, const_cast<char*>(png->data()));
  return cv::imdecode(bytes, cv::IMREAD_COLOR);
}

// Pixel colours as (r, g, b).
struct Rgb {
  int r, g, b;
};
Rgb At(const cv::Mat& image, int x, int y) {
  const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
  return {bgr[2], bgr[1], bgr[0]};
}
bool Reddish(Rgb c) { return c.r > c.b + 80; }
bool Bluish(Rgb c) { return c.b > c.r + 80; }

// 200 × 100 cells: the northern half (rows 50..99) 10 mm higher than the southern half, and a
// hole without data in the south-west corner.
HeightGrid TwoLevelFloor() {
  HeightGrid grid(Frame(200, 100));
  for (int row = 0; row < 100; ++row) {
    for (int col = 0; col < 200; ++col) grid.at(col, row) = row >= 50 ? 1.010f : 1.000f;
  }
  for (int row = 0; row < 10; ++row) {
    for (int col = 0; col < 10; ++col) grid.at(col, row) = HeightGrid::kNoData;
  }
  return grid;
}

TEST(RenderHeightMapTest, NorthIsUpHighIsRedAndTheLegendIsOnTheRight) {
  const HeightGrid floor = TwoLevelFloor();
  const cv::Mat image = Decode(RenderHeightMap(InMemoryGridSource(floor)));
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 320);
  EXPECT_EQ(image.rows, 280);
  // Image row 10 shows grid row 89 (north, high): red; image row 80 shows grid row 19: blue.
  EXPECT_TRUE(Reddish(At(image, 100, 10)));
  EXPECT_TRUE(Bluish(At(image, 100, 80)));
  // The hole (grid rows 0..9, columns 0..9) is at the bottom-left of the map, light grey.
  const Rgb hole = At(image, 5, 95);
  EXPECT_EQ(hole.r, 220);
  EXPECT_EQ(hole.g, 220);
  EXPECT_EQ(hole.b, 220);
  // Legend colour bar right of the map: red at the top, blue at the bottom.
  EXPECT_TRUE(Reddish(At(image, 200 + 19, 28)));
  EXPECT_TRUE(Bluish(At(image, 200 + 19, 224)));
  // Some tick text (black-ish) right of the bar.
  int dark = 0;
  for (int y = 20; y < 240; ++y) {
    for (int x = 240; x < 320; ++x) dark += At(image, x, y).r < 100;
  }
  EXPECT_GT(dark, 20);
  // The scale bar below the map is black.
  const Rgb bar = At(image, 12, 240 + 22);
  EXPECT_LT(bar.r + bar.g + bar.b, 60);
  // Outside the map and legend: white.
  const Rgb blank = At(image, 100, 200);
  EXPECT_EQ(blank.r + blank.g + blank.b, 3 * 255);
}

TEST(RenderHeightMapTest, DownsamplesAndHonoursAGivenRange) {
  MapRenderOptions options;
  options.cells_per_pixel = 4;
  options.legend = false;
  options.scale_bar = false;
  options.min_height_m = 1.010;  // everything at or below the low end: blue
  options.max_height_m = 1.100;
  const HeightGrid floor = TwoLevelFloor();
  const cv::Mat image = Decode(RenderHeightMap(InMemoryGridSource(floor), options));
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 50);
  EXPECT_EQ(image.rows, 25);
  EXPECT_TRUE(Bluish(At(image, 25, 2)));
  EXPECT_TRUE(Bluish(At(image, 25, 20)));
}

TEST(RenderDeviationMapTest, BumpsRedDipsBlueFlatNeutral) {
  HeightGrid dev(Frame(100, 60));
  for (float& d : dev.values()) d = 0;
  dev.at(20, 30) = 0.005f;
  dev.at(70, 30) = -0.005f;
  MapRenderOptions options;
  options.deviation_range_mm = 5;
  const InMemoryGridSource source(dev);
  const cv::Mat image = Decode(RenderDeviationMap(source, options));
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 100 + 120);
  const Rgb bump = At(image, 20, 59 - 30);
  EXPECT_EQ(bump.r, 180);  // the top of the CoolToWarm scale
  EXPECT_EQ(bump.b, 38);
  EXPECT_TRUE(Bluish(At(image, 70, 59 - 30)));
  const Rgb flat = At(image, 50, 10);
  EXPECT_EQ(flat.r, 221);
  EXPECT_EQ(flat.b, 221);

  // Downsampled 4×: the pixel covering the bump keeps its full colour.
  options.cells_per_pixel = 4;
  const cv::Mat small = Decode(RenderDeviationMap(source, options));
  EXPECT_EQ(At(small, 5, 15 - 1 - 7).r, 180);
}

TEST(RenderDeviationMapTest, DefaultRangeIsThePercentile) {
  HeightGrid dev(Frame(100, 100));
  for (int i = 0; i < 10000; ++i) dev.values()[i] = (i % 100 < 50 ? 1 : -1) * 0.0001f * (i % 50);
  dev.values()[0] = 0.5f;  // one outlier does not set the scale
  const InMemoryGridSource source(dev);
  MapRenderOptions options;
  const absl::StatusOr<double> r = DeviationColorRangeM(source, options);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_GT(*r, 0.0045);
  EXPECT_LT(*r, 0.0050);
  options.deviation_range_mm = 2;
  const absl::StatusOr<double> given = DeviationColorRangeM(source, options);
  ASSERT_TRUE(given.ok()) << given.status();
  EXPECT_DOUBLE_EQ(*given, 0.002);
}

TEST(RenderAnalysisMapTest, RegionsBoxedInRed) {
  HeightGrid dev(Frame(200, 100));
  for (float& d : dev.values()) d = 0;
  for (int row = 40; row <= 59; ++row) {
    for (int col = 50; col <= 69; ++col) dev.at(col, row) = 0.006f;
  }
  for (int row = 0; row < 5; ++row) dev.at(150, row) = HeightGrid::kNoData;
  DeviationRegion region;
  region.id = 1;
  region.box = MakeCellBox(dev.frame(), 50, 40, 69, 59);
  const cv::Mat image = Decode(RenderAnalysisMap(InMemoryGridSource(dev), {region}));
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 320);
  EXPECT_EQ(image.rows, 280);
  // Cells of the region occupy pixels x 50..69, y 40..59; the box runs one pixel outside them.
  for (const auto& [x, y] : {std::pair{49, 39}, {70, 60}, {60, 39}, {49, 50}, {70, 45}}) {
    const Rgb c = At(image, x, y);
    EXPECT_EQ(c.r, 255) << x << "," << y;
    EXPECT_EQ(c.g, 0) << x << "," << y;
    EXPECT_EQ(c.b, 0) << x << "," << y;
  }
  const Rgb inside = At(image, 60, 50);
  EXPECT_EQ(inside.r, 128);
  EXPECT_EQ(inside.g, 0);
  const Rgb floor = At(image, 150, 20);
  EXPECT_EQ(floor.r + floor.g + floor.b, 3 * 255);
  const Rgb no_data = At(image, 150, 97);
  EXPECT_EQ(no_data.r, 220);
  // The id label above the box is red-ish text.
  int label = 0;
  for (int y = 25; y < 38; ++y) {
    for (int x = 46; x < 60; ++x) label += Reddish(At(image, x, y));
  }
  EXPECT_GT(label, 3);
}

TEST(RenderTest, RejectsEmptyGridsAndBadOptions) {
  const HeightGrid empty;
  EXPECT_FALSE(RenderHeightMap(InMemoryGridSource(empty)).ok());
  const HeightGrid small(Frame(4, 4));
  MapRenderOptions options;
  options.cells_per_pixel = 0;
  EXPECT_FALSE(RenderDeviationMap(InMemoryGridSource(small), options).ok());
  options = {};
  options.deviation_range_mm = -1;
  EXPECT_FALSE(RenderDeviationMap(InMemoryGridSource(small), options).ok());
}

// 1100 × 901 cells of deviations (metres, a few mm either way), 5 % of them without data and a
// block without data across the first band edge: taller than one band, and neither side a
// multiple of 3 cells.
HeightGrid RandomDeviations() {
  HeightGrid grid(Frame(1100, 901));
  std::mt19937 random(7);
  std::normal_distribution<float> deviation(0, 0.002f);
  std::uniform_real_distribution<float> unit(0, 1);
  for (float& d : grid.values()) d = unit(random) < 0.05f ? HeightGrid::kNoData : deviation(random);
  for (int row = 250; row < 270; ++row) {
    for (int col = 300; col < 330; ++col) grid.at(col, row) = HeightGrid::kNoData;
  }
  return grid;
}

// Options that force 3 cells a pixel on RandomDeviations(), so a band is 258 rows (a 256-row band
// would split pixel rows) and the last pixel row is partial.
MapRenderOptions ThreeCellsAPixel() {
  MapRenderOptions options;
  options.max_map_pixels = 400;
  return options;
}

void ExpectSameBytes(const absl::StatusOr<std::string>& from_file,
                     const absl::StatusOr<std::string>& from_memory) {
  ASSERT_TRUE(from_file.ok()) << from_file.status();
  ASSERT_TRUE(from_memory.ok()) << from_memory.status();
  EXPECT_FALSE(from_file->empty());
  EXPECT_TRUE(*from_file == *from_memory)
      << "the PNGs differ (" << from_file->size() << " and " << from_memory->size() << " bytes)";
}

TEST(RenderFromFileTest, EqualsTheInMemoryRenderByteForByte) {
  const HeightGrid dev = RandomDeviations();
  HeightGrid heights = dev;
  for (float& z : heights.values()) z += 1.5f;
  const TempDir dir;
  const std::unique_ptr<GridFile> dev_file = WriteGridFile(dir.path() + "/deviation.f32", dev);
  const std::unique_ptr<GridFile> heights_file =
      WriteGridFile(dir.path() + "/heights.f32", heights);
  ASSERT_TRUE(dev_file != nullptr && heights_file != nullptr);
  const MapRenderOptions options = ThreeCellsAPixel();
  ASSERT_EQ(PlanMapLayout(dev.frame(), options).cells_per_pixel, 3);
  const InMemoryGridSource dev_memory(dev);
  DeviationRegion region;
  region.id = 4;
  region.box = MakeCellBox(dev.frame(), 500, 240, 560, 280);

  ExpectSameBytes(RenderHeightMap(*heights_file, options),
                  RenderHeightMap(InMemoryGridSource(heights), options));
  ExpectSameBytes(RenderDeviationMap(*dev_file, options), RenderDeviationMap(dev_memory, options));
  ExpectSameBytes(RenderAnalysisMap(*dev_file, {region}, options),
                  RenderAnalysisMap(dev_memory, {region}, options));
}

// Every map pixel against its 3 × 3 cells read one by one from the whole grid.
TEST(RenderFromFileTest, EveryPixelAggregatesItsCellsAcrossBandEdges) {
  const HeightGrid dev = RandomDeviations();
  const TempDir dir;
  const std::unique_ptr<GridFile> file = WriteGridFile(dir.path() + "/deviation.f32", dev);
  ASSERT_NE(file, nullptr);
  MapRenderOptions options = ThreeCellsAPixel();
  options.min_height_m = -0.004;
  options.max_height_m = 0.004;
  options.deviation_range_mm = 4;
  const MapLayout layout = PlanMapLayout(dev.frame(), options);
  const cv::Mat height_map = Decode(RenderHeightMap(*file, options));
  const cv::Mat deviation_map = Decode(RenderDeviationMap(*file, options));
  const cv::Mat analysis_map = Decode(RenderAnalysisMap(*file, {}, options));
  ASSERT_FALSE(height_map.empty() || deviation_map.empty() || analysis_map.empty());

  int mismatches = 0;
  auto expect_pixel = [&](const cv::Mat& image, int x, int y, const std::array<uint8_t, 3>& rgb,
                          const char* map) {
    const Rgb c = At(image, x, y);
    if (c.r == rgb[0] && c.g == rgb[1] && c.b == rgb[2]) return;
    if (mismatches++ < 5) ADD_FAILURE() << map << " map, pixel " << x << "," << y;
  };
  const std::array<uint8_t, 3> white = {255, 255, 255};
  for (int y = 0; y < layout.map_height_px; ++y) {
    for (int x = 0; x < layout.map_width_px; ++x) {
      const int row0 = (layout.map_height_px - 1 - y) * 3;
      double sum = 0, worst = 0;
      int count = 0;
      bool out = false;
      for (int row = row0; row < std::min(row0 + 3, dev.height()); ++row) {
        for (int col = 3 * x; col < std::min(3 * x + 3, dev.width()); ++col) {
          const float d = dev.at(col, row);
          if (std::isnan(d)) continue;
          sum += d;
          if (count == 0 || std::abs(d) > std::abs(worst)) worst = d;
          out = out || std::abs(d) > options.tolerance_m;
          ++count;
        }
      }
      if (count == 0) {
        expect_pixel(height_map, x, y, options.no_data_rgb, "height");
        expect_pixel(deviation_map, x, y, options.no_data_rgb, "deviation");
        expect_pixel(analysis_map, x, y, options.no_data_rgb, "analysis");
        continue;
      }
      expect_pixel(height_map, x, y, CoolToWarm((sum / count + 0.004) / 0.008), "height");
      expect_pixel(deviation_map, x, y, CoolToWarm(0.5 + 0.5 * worst / 0.004), "deviation");
      expect_pixel(analysis_map, x, y, out ? options.out_of_tolerance_rgb : white, "analysis");
    }
  }
  EXPECT_EQ(mismatches, 0);
}
std::vector<float> ValidValues(const HeightGrid& grid) {
  std::vector<float> values;
  for (float v : grid.values()) {
    if (!std::isnan(v)) values.push_back(v);
  }
  return values;
}

// The value of rank floor(q × (n − 1)), as the job's colour range took it before.
double ExactQuantile(std::vector<float> values, double q) {
  const auto it = values.begin() + static_cast<ptrdiff_t>(q * (values.size() - 1));
  std::nth_element(values.begin(), it, values.end());
  return *it;
}

constexpr double kBinM = 1e-5;  // the documented quantile resolution, 0.01 mm

TEST(MapColorRangeTest, DeviationQuantileIsWithinOneBinOfTheExactOne) {
  const HeightGrid dev = RandomDeviations();
  std::vector<float> magnitudes = ValidValues(dev);
  for (float& m : magnitudes) m = std::abs(m);
  for (double q : {0.5, 0.9, 0.99, 1.0}) {
    MapRenderOptions options;
    options.deviation_percentile = q;
    const absl::StatusOr<double> r = DeviationColorRangeM(InMemoryGridSource(dev), options);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_NEAR(*r, ExactQuantile(magnitudes, q), kBinM) << q;
  }
}

TEST(MapColorRangeTest, HeightQuantilesAreWithinOneBinOfTheExactOnes) {
  HeightGrid heights = RandomDeviations();
  for (float& z : heights.values()) z += 12.5f;
  heights.at(3, 3) = 40;  // stray cells far off
  heights.at(4, 3) = -7;
  const std::vector<float> values = ValidValues(heights);
  const absl::StatusOr<std::pair<double, double>> range =
      HeightColorRange(InMemoryGridSource(heights), 0.005, 0.995);
  ASSERT_TRUE(range.ok()) << range.status();
  // The 47 m span coarsens the bins: 0.01 mm × 2^3 covers it in 2^20 bins.
  EXPECT_NEAR(range->first, ExactQuantile(values, 0.005), 8 * kBinM);
  EXPECT_NEAR(range->second, ExactQuantile(values, 0.995), 8 * kBinM);

  heights.at(3, 3) = heights.at(4, 3) = 12.5f;
  const std::vector<float> narrow = ValidValues(heights);
  const absl::StatusOr<std::pair<double, double>> narrow_range =
      HeightColorRange(InMemoryGridSource(heights), 0.005, 0.995);
  ASSERT_TRUE(narrow_range.ok()) << narrow_range.status();
  EXPECT_NEAR(narrow_range->first, ExactQuantile(narrow, 0.005), kBinM);
  EXPECT_NEAR(narrow_range->second, ExactQuantile(narrow, 0.995), kBinM);
}

TEST(MapColorRangeTest, HeightRangeOfEmptyAndFlatGrids) {
  const HeightGrid no_cells;
  const HeightGrid no_data(Frame(30, 20));
  for (const HeightGrid* empty : {&no_cells, &no_data}) {
    const absl::StatusOr<std::pair<double, double>> range =
        HeightColorRange(InMemoryGridSource(*empty), 0.005, 0.995);
    ASSERT_TRUE(range.ok()) << range.status();
    EXPECT_EQ(*range, (std::pair{0.0, 1.0}));
  }

  HeightGrid flat(Frame(30, 20));
  for (float& z : flat.values()) z = 1.25f;
  flat.at(0, 0) = HeightGrid::kNoData;
  const absl::StatusOr<std::pair<double, double>> range =
      HeightColorRange(InMemoryGridSource(flat), 0.005, 0.995);
  ASSERT_TRUE(range.ok()) << range.status();
  EXPECT_DOUBLE_EQ(range->first, 1.25);
  EXPECT_DOUBLE_EQ(range->second, 1.25 + 0.001);

  EXPECT_EQ(HeightColorRange(InMemoryGridSource(flat), 0.6, 0.4).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(HeightColorRange(InMemoryGridSource(flat), -0.1, 0.4).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace scanforge
