#include "services/ground/analysis/deviation_regions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "common/raster/grid_file.h"
#include "tests/testing/grid_sources.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

HeightGrid FlatDeviation(int width, int height) {
  GridFrame frame;
  frame.origin_x = 0;
  frame.origin_y = 0;
  frame.resolution = 0.01;
  frame.width = width;
  frame.height = height;
  HeightGrid grid(frame);
  for (float& z : grid.values()) z = 0;
  return grid;
}

void Plant(HeightGrid& grid, int col0, int row0, int col1, int row1, float value) {
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) grid.at(col, row) = value;
  }
}

TEST(DeviationRegionsTest, ExactBoxesForPlantedBumps) {
  HeightGrid dev = FlatDeviation(400, 300);
  Plant(dev, 50, 40, 69, 59, 0.006f);       // 20 × 20 cells, +6 mm
  Plant(dev, 300, 200, 319, 214, -0.005f);  // 20 × 15 cells, −5 mm
  dev.at(305, 205) = -0.008f;
  dev.at(10, 10) = HeightGrid::kNoData;  // no data is never a region

  const absl::StatusOr<std::vector<DeviationRegion>> regions =
      FindDeviationRegions(InMemoryGridSource(dev));
  ASSERT_TRUE(regions.ok()) << regions.status();
  ASSERT_EQ(regions->size(), 2u);

  const DeviationRegion& dip = (*regions)[0];  // worst first
  EXPECT_EQ(dip.id, 1);
  EXPECT_EQ(dip.box.min_col, 300);
  EXPECT_EQ(dip.box.max_col, 319);
  EXPECT_EQ(dip.box.min_row, 200);
  EXPECT_EQ(dip.box.max_row, 214);
  EXPECT_NEAR(dip.box.min_x, 3.00, 1e-9);
  EXPECT_NEAR(dip.box.max_x, 3.20, 1e-9);
  EXPECT_NEAR(dip.box.min_y, 2.00, 1e-9);
  EXPECT_NEAR(dip.box.max_y, 2.15, 1e-9);
  EXPECT_EQ(dip.cell_count, 300);
  EXPECT_NEAR(dip.area_m2, 0.03, 1e-9);
  EXPECT_NEAR(dip.max_abs_deviation_m, 0.008, 1e-6);
  EXPECT_NEAR(dip.worst_deviation_m, -0.008, 1e-6);
  EXPECT_EQ(dip.worst_col, 305);
  EXPECT_EQ(dip.worst_row, 205);
  EXPECT_NEAR(dip.worst_x, 3.055, 1e-9);
  EXPECT_NEAR(dip.worst_y, 2.055, 1e-9);
  EXPECT_NEAR(dip.mean_deviation_m, (299 * -0.005 - 0.008) / 300, 1e-7);

  const DeviationRegion& bump = (*regions)[1];
  EXPECT_EQ(bump.id, 2);
  EXPECT_NEAR(bump.box.min_x, 0.50, 1e-9);
  EXPECT_NEAR(bump.box.max_x, 0.70, 1e-9);
  EXPECT_NEAR(bump.box.min_y, 0.40, 1e-9);
  EXPECT_NEAR(bump.box.max_y, 0.60, 1e-9);
  EXPECT_EQ(bump.cell_count, 400);
  EXPECT_NEAR(bump.mean_deviation_m, 0.006, 1e-6);
}

// Two 20 × 20 bumps side by side with `gap` empty columns between them.
std::vector<DeviationRegion> TwoBumps(int gap, double merge_distance_m) {
  HeightGrid dev = FlatDeviation(200, 100);
  Plant(dev, 20, 30, 39, 49, 0.004f);
  Plant(dev, 40 + gap, 40, 59 + gap, 59, -0.004f);
  DeviationRegionOptions options;
  options.merge_distance_m = merge_distance_m;
  return FindDeviationRegions(InMemoryGridSource(dev), options).value();
}

TEST(DeviationRegionsTest, CloseRegionsMergeIntoOneBox) {
  // 10 empty cells = 0.10 m clearance: merged at 0.10 m, one box over both.
  const std::vector<DeviationRegion> merged = TwoBumps(10, 0.10);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged[0].box.min_col, 20);
  EXPECT_EQ(merged[0].box.max_col, 69);
  EXPECT_EQ(merged[0].box.min_row, 30);
  EXPECT_EQ(merged[0].box.max_row, 59);
  EXPECT_EQ(merged[0].cell_count, 800);
  EXPECT_NEAR(merged[0].mean_deviation_m, 0.0, 1e-9);
  // 11 empty cells is farther than 0.10 m: two regions.
  EXPECT_EQ(TwoBumps(11, 0.10).size(), 2u);
  // No merge distance: only touching (8-connected) cells group.
  EXPECT_EQ(TwoBumps(0, 0.0).size(), 1u);
  EXPECT_EQ(TwoBumps(1, 0.0).size(), 2u);
}

TEST(DeviationRegionsTest, ToleranceIsStrictAndSmallRegionsAreDropped) {
  HeightGrid dev = FlatDeviation(100, 100);
  Plant(dev, 10, 10, 29, 29, 0.003f);  // exactly at the tolerance: not out of it
  Plant(dev, 60, 60, 62, 62, 0.009f);  // 9 cells = 0.0009 m² < 0.01 m²
  DeviationRegionOptions options;
  options.tolerance_m = static_cast<double>(0.003f);
  EXPECT_TRUE(FindDeviationRegions(InMemoryGridSource(dev), options)->empty());
  options.min_region_area_m2 = 0;
  ASSERT_EQ(FindDeviationRegions(InMemoryGridSource(dev), options)->size(), 1u);
  options.tolerance_m = 0.002;
  EXPECT_EQ(FindDeviationRegions(InMemoryGridSource(dev), options)->size(), 2u);
}

TEST(DeviationRegionsTest, RejectsInvalidOptions) {
  DeviationRegionOptions options;
  options.tolerance_m = -1;
  EXPECT_EQ(FindDeviationRegions(InMemoryGridSource(FlatDeviation(3, 3)), options).status().code(),
            absl::StatusCode::kInvalidArgument);
  options = {};
  options.merge_distance_m = std::nan("");
  EXPECT_EQ(FindDeviationRegions(InMemoryGridSource(FlatDeviation(3, 3)), options).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// The number of clusters of `runs` at 1 cm cells.
int Clusters(const std::vector<CellRun>& runs, double merge_distance_m) {
  GridFrame frame;
  frame.resolution = 0.01;
  frame.width = 200;
  frame.height = 200;
  int count = 0;
  ClusterRuns(frame, runs, merge_distance_m, &count);
  return count;
}

TEST(ClusterRunsTest, DiagonalClearanceUsesTheLargerAxisGap) {
  // 4 rows and 2 columns of clearance: Chebyshev clearance 4 cells.
  const std::vector<CellRun> runs = {{5, 5, 6}, {10, 8, 9}};
  EXPECT_EQ(Clusters(runs, 0.04), 1);
  EXPECT_EQ(Clusters(runs, 0.03), 2);
}

TEST(ClusterRunsTest, RunsMergeAtExactlyTheGapAndNotOneCellFarther) {
  // 0.03 m at 1 cm: a gap of 3 cells.
  // Along a row: 3 and 4 empty cells between the runs.
  EXPECT_EQ(Clusters({{0, 0, 5}, {0, 8, 10}}, 0.03), 1);
  EXPECT_EQ(Clusters({{0, 0, 5}, {0, 9, 10}}, 0.03), 2);
  // Across rows: 3 and 4 empty rows between overlapping runs.
  EXPECT_EQ(Clusters({{0, 0, 5}, {4, 0, 5}}, 0.03), 1);
  EXPECT_EQ(Clusters({{0, 0, 5}, {5, 0, 5}}, 0.03), 2);
  // A later run west and east of an earlier one, 3 and 4 columns clear, 3 rows up.
  EXPECT_EQ(Clusters({{0, 10, 15}, {4, 2, 7}}, 0.03), 1);
  EXPECT_EQ(Clusters({{0, 10, 15}, {4, 1, 6}}, 0.03), 2);
  EXPECT_EQ(Clusters({{0, 10, 15}, {4, 18, 20}}, 0.03), 1);
  EXPECT_EQ(Clusters({{0, 10, 15}, {4, 19, 20}}, 0.03), 2);
  // No merge distance: 8-connectivity.
  EXPECT_EQ(Clusters({{0, 0, 5}, {1, 5, 6}}, 0), 1);
  EXPECT_EQ(Clusters({{0, 0, 5}, {1, 6, 7}}, 0), 2);
  EXPECT_EQ(Clusters({{0, 0, 5}, {0, 6, 7}}, 0), 2);
}

TEST(ClusterRunsTest, LooksPastRowsOutOfReachAndNumbersByFirstRun) {
  GridFrame frame;
  frame.resolution = 0.01;
  frame.width = 200;
  frame.height = 200;
  int count = 0;
  // Run 3 reaches run 0 over two rows whose runs are out of its reach.
  EXPECT_EQ(ClusterRuns(frame, {{0, 0, 2}, {1, 50, 52}, {2, 100, 102}, {3, 0, 2}}, 0.03, &count),
            (std::vector<int32_t>{0, 1, 2, 0}));
  EXPECT_EQ(count, 3);
  // Two clusters that a later run joins become one, numbered by its first run.
  EXPECT_EQ(ClusterRuns(frame, {{0, 20, 22}, {5, 0, 2}, {5, 30, 32}, {6, 2, 30}}, 0, &count),
            (std::vector<int32_t>{0, 1, 1, 1}));
  EXPECT_EQ(count, 2);
  EXPECT_TRUE(ClusterRuns(frame, {}, 0.03, &count).empty());
  EXPECT_EQ(count, 0);
}

void ExpectSameRegions(const std::vector<DeviationRegion>& a,
                       const std::vector<DeviationRegion>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].box.min_col, b[i].box.min_col);
    EXPECT_EQ(a[i].box.min_row, b[i].box.min_row);
    EXPECT_EQ(a[i].box.max_col, b[i].box.max_col);
    EXPECT_EQ(a[i].box.max_row, b[i].box.max_row);
    EXPECT_EQ(a[i].box.min_x, b[i].box.min_x);
    EXPECT_EQ(a[i].box.min_y, b[i].box.min_y);
    EXPECT_EQ(a[i].box.max_x, b[i].box.max_x);
    EXPECT_EQ(a[i].box.max_y, b[i].box.max_y);
    EXPECT_EQ(a[i].cell_count, b[i].cell_count);
    EXPECT_EQ(a[i].area_m2, b[i].area_m2);
    EXPECT_EQ(a[i].max_abs_deviation_m, b[i].max_abs_deviation_m);
    EXPECT_EQ(a[i].mean_deviation_m, b[i].mean_deviation_m);
    EXPECT_EQ(a[i].worst_col, b[i].worst_col);
    EXPECT_EQ(a[i].worst_row, b[i].worst_row);
    EXPECT_EQ(a[i].worst_x, b[i].worst_x);
    EXPECT_EQ(a[i].worst_y, b[i].worst_y);
    EXPECT_EQ(a[i].worst_deviation_m, b[i].worst_deviation_m);
  }
}

// The region whose box starts at (min_col, min_row), or null.
const DeviationRegion* RegionAt(const std::vector<DeviationRegion>& regions, int min_col,
                                int min_row) {
  for (const DeviationRegion& region : regions) {
    if (region.box.min_col == min_col && region.box.min_row == min_row) return &region;
  }
  return nullptr;
}

TEST(DeviationRegionsTest, GridFileGivesTheInMemoryRegionsAcrossBandBorders) {
  // 600 rows: bands of 256 rows end after rows 255 and 511, and the last band is partial.
  HeightGrid dev = FlatDeviation(700, 600);
  Plant(dev, 100, 240, 130, 270, 0.006f);   // across the first band border
  Plant(dev, 400, 500, 430, 530, -0.007f);  // across the second
  // 8 empty rows (within 0.10 m) between a run in one band and a run in the next: one region.
  Plant(dev, 500, 245, 520, 250, 0.005f);
  Plant(dev, 505, 259, 525, 265, -0.005f);
  // 11 empty rows across the border: two regions.
  Plant(dev, 600, 240, 620, 250, 0.005f);
  Plant(dev, 600, 262, 620, 270, 0.005f);
  Plant(dev, 680, 590, 699, 599, -0.004f);  // in the corner, up to the last row and column
  // Speckle: many short runs that merge into one region, with cells without data among them.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> speckle(-0.006f, 0.006f);
  for (int row = 100; row < 200; ++row) {
    for (int col = 200; col < 300; ++col) dev.at(col, row) = speckle(random);
  }
  for (int i = 0; i < 300; ++i) dev.at(200 + i % 100, 100 + (i * 37) % 100) = HeightGrid::kNoData;
  dev.at(115, 255) = 0.009f;

  const TempDir dir;
  const std::string path = dir.path() + "/deviation.f32";
  const std::unique_ptr<GridFile> file = WriteGridFile(path, dev);
  ASSERT_NE(file, nullptr);
  const WindowRecorder recorder(*file);
  const absl::StatusOr<std::vector<DeviationRegion>> from_file = FindDeviationRegions(recorder);
  ASSERT_TRUE(from_file.ok()) << from_file.status();
  const absl::StatusOr<std::vector<DeviationRegion>> in_memory =
      FindDeviationRegions(InMemoryGridSource(dev));
  ASSERT_TRUE(in_memory.ok()) << in_memory.status();
  ExpectSameRegions(*from_file, *in_memory);
  EXPECT_LE(recorder.largest_window(), 700 * 256);

  ASSERT_EQ(from_file->size(), 7u);
  const DeviationRegion& worst = (*from_file)[0];
  EXPECT_EQ(worst.box.min_col, 100);
  EXPECT_EQ(worst.box.max_row, 270);
  EXPECT_EQ(worst.cell_count, 31 * 31);
  EXPECT_EQ(worst.worst_col, 115);
  EXPECT_EQ(worst.worst_row, 255);
  const DeviationRegion* joined = RegionAt(*from_file, 500, 245);
  ASSERT_NE(joined, nullptr);
  EXPECT_EQ(joined->box.max_col, 525);
  EXPECT_EQ(joined->box.max_row, 265);
  EXPECT_EQ(joined->cell_count, 21 * 6 + 21 * 7);
  const DeviationRegion* south = RegionAt(*from_file, 600, 240);
  ASSERT_NE(south, nullptr);
  EXPECT_EQ(south->box.max_row, 250);
  ASSERT_NE(RegionAt(*from_file, 600, 262), nullptr);
  const DeviationRegion* across = RegionAt(*from_file, 400, 500);
  ASSERT_NE(across, nullptr);
  EXPECT_EQ(across->cell_count, 31 * 31);
  const DeviationRegion* corner = RegionAt(*from_file, 680, 590);
  ASSERT_NE(corner, nullptr);
  EXPECT_EQ(corner->box.max_col, 699);
  EXPECT_EQ(corner->box.max_row, 599);
}

}  // namespace
}  // namespace scanforge
