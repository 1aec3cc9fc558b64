#include "services/ground/analysis/deviation_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

GridFrame Frame(int width, int height, double resolution = 0.01) {
  GridFrame frame;
  frame.origin_x = 10;
  frame.origin_y = -5;
  frame.resolution = resolution;
  frame.width = width;
  frame.height = height;
  return frame;
}

TEST(DeviationWindowTest, OddWidthNearestToTheWindow) {
  EXPECT_EQ(DeviationWindowHalfCells(Frame(1, 1), 1.0), 50);   // 101 cells
  EXPECT_EQ(DeviationWindowHalfCells(Frame(1, 1), 0.5), 25);   // 51 cells
  EXPECT_EQ(DeviationWindowHalfCells(Frame(1, 1), 0.004), 0);  // at least the cell itself
  EXPECT_EQ(DeviationWindowHalfCells(Frame(1, 1, 0.1), 1.0), 5);
}

TEST(DeviationMapTest, TiltedPlaneIsZeroInTheInterior) {
  HeightGrid grid(Frame(200, 150));
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      // A warehouse floor 250 m above datum, sloping 1 % east and 2 % north.
      grid.at(col, row) = static_cast<float>(250.0 + 0.01 * col * 0.01 + 0.02 * row * 0.01);
    }
  }
  const HeightGrid dev = DeviationMap(grid, 0.5);
  ASSERT_EQ(dev.frame(), grid.frame());
  const int half = 25;
  for (int row = half; row < grid.height() - half; ++row) {
    for (int col = half; col < grid.width() - half; ++col) {
      // float storage of 250 m heights quantises to ~15 µm; the mean is exact to well below that.
      ASSERT_NEAR(dev.at(col, row), 0.0, 3e-5) << col << "," << row;
    }
  }
}

TEST(DeviationMapTest, BumpPeakIsHeightMinusWindowMean) {
  HeightGrid grid(Frame(301, 301));
  for (float& z : grid.values()) z = 0;
  // An 11 × 11 cell bump of 5 mm centred on cell (150, 150).
  for (int row = 145; row <= 155; ++row) {
    for (int col = 145; col <= 155; ++col) grid.at(col, row) = 0.005f;
  }
  const HeightGrid dev = DeviationMap(grid, 1.0);  // 101 × 101 window
  const double expected = 0.005 * (1.0 - 121.0 / (101.0 * 101.0));
  EXPECT_NEAR(dev.at(150, 150), expected, 1e-7);
  // A flat cell far from the bump sees no deviation; one whose window holds the bump sits below.
  EXPECT_NEAR(dev.at(20, 20), 0.0, 1e-9);
  EXPECT_NEAR(dev.at(150, 105), -0.005 * 121.0 / (101.0 * 101.0), 1e-7);
  // Row 100's window (rows 50..150) holds only the bump's rows 145..150: 6 × 11 cells.
  EXPECT_NEAR(dev.at(150, 100), -0.005 * 66.0 / (101.0 * 101.0), 1e-7);
  // Row 94's window ends at row 144, just short of the bump.
  EXPECT_NEAR(dev.at(150, 94), 0.0, 1e-9);
}

TEST(DeviationMapTest, MatchesBruteForceWithHoles) {
  HeightGrid grid(Frame(37, 23));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> height(-0.01, 0.01);
  std::uniform_int_distribution<int> hole(0, 4);
  for (float& z : grid.values()) z = hole(rng) == 0 ? HeightGrid::kNoData : height(rng);
  const int half = 3;
  const HeightGrid dev = DeviationMap(grid, 0.07);
  ASSERT_EQ(DeviationWindowHalfCells(grid.frame(), 0.07), half);
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      if (!grid.has(col, row)) {
        EXPECT_TRUE(std::isnan(dev.at(col, row)));
        continue;
      }
      double sum = 0;
      int count = 0;
      for (int r = row - half; r <= row + half; ++r) {
        for (int c = col - half; c <= col + half; ++c) {
          if (!grid.frame().Contains(c, r) || !grid.has(c, r)) continue;
          sum += grid.at(c, r);
          ++count;
        }
      }
      EXPECT_NEAR(dev.at(col, row), grid.at(col, row) - sum / count, 1e-7) << col << "," << row;
    }
  }
}

TEST(DeviationMapTest, TiledEqualsWholeGridAcrossBlockBorders) {
  // 2.3 x 1.7 m at 1 cm, 1 m window: every cell's window spans several 64-cell blocks.
  GridFrame frame = Frame(230, 170);
  frame.origin_y = 312.5;
  HeightGrid grid(frame);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-0.002, 0.002);
  std::uniform_int_distribution<int> hole(0, 6);
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      grid.at(col, row) =
          hole(rng) == 0 ? HeightGrid::kNoData : static_cast<float>(0.01 * col * 0.01 + noise(rng));
    }
  }
  const HeightGrid whole = DeviationMap(grid, 1.0);
  TempDir dir;
  absl::StatusOr<std::unique_ptr<GridFile>> out = GridFile::Create(dir.path() + "/d.f32", frame);
  ASSERT_TRUE(out.ok());
  ASSERT_TRUE(DeviationMapTiled(InMemoryGridSource(grid), **out, 1.0, 2, 64).ok());
  HeightGrid tiled(frame);
  ASSERT_TRUE((*out)->Read(0, 0, frame.width, frame.height, tiled.values().data()).ok());
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      if (!grid.has(col, row)) {
        ASSERT_TRUE(std::isnan(tiled.at(col, row)));
        continue;
      }
      ASSERT_NEAR(tiled.at(col, row), whole.at(col, row), 1e-7) << col << "," << row;
    }
  }
}

TEST(DeviationMapTest, EmptyAndAllMissingGrids) {
  EXPECT_EQ(DeviationMap(HeightGrid()).values().size(), 0u);
  const HeightGrid dev = DeviationMap(HeightGrid(Frame(5, 4)));
  for (float d : dev.values()) EXPECT_TRUE(std::isnan(d));
}

}  // namespace
}  // namespace scanforge
