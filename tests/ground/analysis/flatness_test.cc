#include "services/ground/analysis/flatness.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "absl/strings/match.h"
#include "common/raster/grid_file.h"
#include "tests/testing/grid_sources.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

LimitTable SingleLimit(double mm_at_1m) { return LimitTable{"test", {{1.0, mm_at_1m / 1000.0}}}; }

// A flat 6 m × 1 m floor at 1 cm with a cosine dip 4 mm deep and 1 m across centred on the centre
// of cell (centre_col, centre_row).
HeightGrid DippedFloor(int centre_col, int centre_row) {
  GridFrame frame;
  frame.resolution = 0.01;
  frame.width = 600;
  frame.height = 110;
  HeightGrid grid(frame);
  for (int row = 0; row < frame.height; ++row) {
    for (int col = 0; col < frame.width; ++col) {
      const double r = 0.01 * std::hypot(col - centre_col, row - centre_row);
      grid.at(col, row) =
          r < 0.5 ? static_cast<float>(-0.004 * 0.5 * (1 + std::cos(std::numbers::pi * r / 0.5)))
                  : 0.0f;
    }
  }
  return grid;
}

TEST(LimitTableTest, InterpolatesAndClampsDin18202Row3) {
  const LimitTable table = Din18202Table3(3);
  ASSERT_TRUE(ValidateLimitTable(table).ok());
  ASSERT_EQ(table.rows.size(), 5u);
  EXPECT_NEAR(table.AllowedDeviation(1.0), 0.004, 1e-12);
  EXPECT_NEAR(table.AllowedDeviation(2.5), 0.007, 1e-12);  // halfway from 4 mm @1 m to 10 mm @4 m
  EXPECT_NEAR(table.AllowedDeviation(0.55), 0.003, 1e-12);
  EXPECT_NEAR(table.AllowedDeviation(0.05), 0.002, 1e-12);  // below the first row: its limit
  EXPECT_NEAR(table.AllowedDeviation(40), 0.015, 1e-12);    // beyond the last row: its limit
}

TEST(LimitTableTest, PresetsByName) {
  const absl::StatusOr<LimitTable> row4 = LimitTablePreset("DIN18202-row4");
  ASSERT_TRUE(row4.ok()) << row4.status();
  const double expected_mm[] = {1, 3, 9, 12, 15};
  const double distances[] = {0.1, 1, 4, 10, 15};
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(row4->rows[i].distance_m, distances[i]);
    EXPECT_DOUBLE_EQ(row4->rows[i].max_deviation_m, expected_mm[i] / 1000);
  }
  const absl::StatusOr<LimitTable> unknown = LimitTablePreset("tr34-fm2");
  EXPECT_EQ(unknown.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(unknown.status().message()), HasSubstr("din18202-row3"));
  EXPECT_EQ(LimitTablePresetNames().size(), 4u);
}

TEST(LimitTableCsvTest, ParsesRowsInMillimetres) {
  const absl::StatusOr<LimitTable> table = ParseLimitTableCsv(
      "# custom floor class\r\nDistance_m, max_deviation_mm\r\n0.5,2\n\n2;6\n", "custom");
  ASSERT_TRUE(table.ok()) << table.status();
  EXPECT_EQ(table->name, "custom");
  ASSERT_EQ(table->rows.size(), 2u);
  EXPECT_DOUBLE_EQ(table->rows[1].distance_m, 2.0);
  EXPECT_DOUBLE_EQ(table->rows[1].max_deviation_m, 0.006);
  EXPECT_NEAR(table->AllowedDeviation(1.25), 0.004, 1e-12);
}

TEST(LimitTableCsvTest, ErrorsNameTheLine) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"distance_m,max_deviation_mm\n1,3\n4,x\n", "line 3: deviation 'x'"},
      {"distance_m,max_deviation_mm\n1,3\n4,9\n2,6\n", "line 4: distance 2 is not greater than 4"},
      {"distance_m,max_deviation_mm\n1,3\n1,4\n", "line 3:"},
      {"distance_m,max_deviation_mm\n0,3\n", "line 2: distance must be > 0"},
      {"distance_m,max_deviation_mm\n1,-3\n", "line 2: deviation must be >= 0"},
      {"distance_m,max_deviation_mm\n1,3,4\n", "line 2: expected"},
      {"\n1,3\n", "line 2: expected the header"},
      {"distance_m,max_deviation_mm\n", "no rows"},
      {"", "empty"},
  };
  for (const Case& c : cases) {
    const absl::StatusOr<LimitTable> table = ParseLimitTableCsv(c.text, "t");
    ASSERT_FALSE(table.ok()) << c.text;
    EXPECT_EQ(table.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(std::string(table.status().message()), HasSubstr(c.message)) << c.text;
  }
}

TEST(LanesTest, ParsesJsonAndCsv) {
  const absl::StatusOr<std::vector<Lane>> json = ParseLanes(
      R"({"lanes": [{"name": "A1", "width_m": 1.2, "points": [[0, 0.5], {"x": 5, "y": 0.5}]},
                    {"name": "B", "points": [[1, 1], [2, 2], [3, 1]]}]})");
  ASSERT_TRUE(json.ok()) << json.status();
  ASSERT_EQ(json->size(), 2u);
  EXPECT_EQ((*json)[0].name, "A1");
  EXPECT_DOUBLE_EQ((*json)[0].width_m, 1.2);
  EXPECT_EQ((*json)[0].points[1], Eigen::Vector2d(5, 0.5));
  EXPECT_EQ((*json)[1].points.size(), 3u);
  EXPECT_DOUBLE_EQ((*json)[1].width_m, 0);

  const absl::StatusOr<std::vector<Lane>> bare =
      ParseLanes(R"([{"name": "C", "points": [[0, 0], [1, 0]]}])");
  ASSERT_TRUE(bare.ok()) << bare.status();
  EXPECT_EQ((*bare)[0].name, "C");

  const absl::StatusOr<std::vector<Lane>> csv =
      ParseLanes("lane,x,y,width_m\nA,0,0,1.5\nB,0,1,\nA,4,0,\nB,4,1\n");
  ASSERT_TRUE(csv.ok()) << csv.status();
  ASSERT_EQ(csv->size(), 2u);
  EXPECT_EQ((*csv)[0].name, "A");
  EXPECT_DOUBLE_EQ((*csv)[0].width_m, 1.5);
  EXPECT_EQ((*csv)[0].points[1], Eigen::Vector2d(4, 0));
  EXPECT_EQ((*csv)[1].points.size(), 2u);
}

TEST(LanesTest, RejectsBadLanes) {
  EXPECT_THAT(std::string(ParseLanes("lane,x,y\nA,0,0\nA,1,zz\n").status().message()),
              HasSubstr("line 3"));
  EXPECT_THAT(std::string(ParseLanes("lane,x,y,width_m\nA,0,0,1\nA,1,0,2\n").status().message()),
              HasSubstr("line 3"));
  EXPECT_THAT(std::string(ParseLanes("lane,x,y\nA,0,0\nA,0,0\n").status().message()),
              HasSubstr("two distinct points"));
  EXPECT_FALSE(ParseLanes(R"({"lanes": [{"name": "A", "points": [[0, 0]]}]})").ok());
  EXPECT_FALSE(ParseLanes(R"({"lanes": [{"name": "A", "points": [[0, "a"], [1, 1]]}]})").ok());
  EXPECT_FALSE(ParseLanes("{not json").ok());
}

TEST(CheckProfileTest, ChordDeviationOfKnownProfiles) {
  // A straight slope never deviates from its chords.
  std::vector<double> slope(100);
  for (int i = 0; i < 100; ++i) slope[i] = 0.002 * i;
  const ProfileFlatness straight = CheckProfile(slope, 0.01, SingleLimit(1), {0.5});
  EXPECT_EQ(straight.checks, 50);  // starts 0..49 for k = 50
  EXPECT_EQ(straight.failed_checks, 0);
  EXPECT_NEAR(straight.deviation_m, 0, 1e-12);

  // One sample 2 mm high in a flat profile: the chord over it measures 2 mm.
  std::vector<double> spike(21, 0.0);
  spike[10] = 0.002;
  const ProfileFlatness bump = CheckProfile(spike, 0.1, SingleLimit(1), {1.0});
  EXPECT_EQ(bump.checks, 11);
  // Placements with the spike at an end fail too: the chord rises to it over flat floor (1.8 mm).
  EXPECT_EQ(bump.failed_checks, 11);
  EXPECT_NEAR(bump.deviation_m, 0.002, 1e-12);
  EXPECT_NEAR(bump.excess_m, 0.001, 1e-12);
  EXPECT_EQ(bump.worst, 10);

  // No data at an end means no check; no data in between is skipped.
  spike[0] = std::nan("");
  spike[5] = std::nan("");
  const ProfileFlatness holes = CheckProfile(spike, 0.1, SingleLimit(1), {1.0});
  EXPECT_EQ(holes.checks, 9);  // the placements starting at 0 and at 5 are gone
}

TEST(LaneFlatnessTest, FourMillimetreDipFailsThreeAndPassesFive) {
  const HeightGrid floor = DippedFloor(300, 50);
  const std::vector<Lane> lanes = {{"main", {{0.005, 0.505}, {5.995, 0.505}}, 0}};

  const auto fail = CheckLaneFlatness(InMemoryGridSource(floor), SingleLimit(3), lanes);
  ASSERT_TRUE(fail.ok()) << fail.status();
  ASSERT_EQ(fail->size(), 1u);
  const LaneFlatnessReport& report = (*fail)[0];
  EXPECT_EQ(report.lane, "main");
  EXPECT_FALSE(report.pass);
  EXPECT_EQ(report.checks, 600 - 100);
  EXPECT_GT(report.failed_checks, 0);
  EXPECT_NEAR(report.length_m, 5.99, 1e-9);
  EXPECT_EQ(report.samples, 600);
  EXPECT_EQ(report.samples_without_data, 0);
  ASSERT_TRUE(report.worst.valid);
  EXPECT_NEAR(report.worst.deviation_m, 0.004, 1e-6);
  EXPECT_NEAR(report.worst.excess_m, 0.001, 1e-6);
  EXPECT_DOUBLE_EQ(report.worst.distance_m, 1.0);
  EXPECT_NEAR(report.worst.worst.x(), 3.005, 1e-6);
  EXPECT_NEAR(report.worst.worst.y(), 0.505, 1e-6);
  EXPECT_NEAR(report.worst.start.x(), 2.505, 1e-6);
  EXPECT_NEAR(report.worst.end.x(), 3.505, 1e-6);
  EXPECT_NEAR(report.worst.station_m, 3.0, 1e-6);

  const auto pass = CheckLaneFlatness(InMemoryGridSource(floor), SingleLimit(5), lanes);
  ASSERT_TRUE(pass.ok());
  EXPECT_TRUE((*pass)[0].pass);
  EXPECT_EQ((*pass)[0].failed_checks, 0);
  EXPECT_NEAR((*pass)[0].worst.excess_m, -0.001, 1e-6);

  // A lane 0.4 m to the side misses the dip's deep part; three tracks across 0.8 m catch it again.
  const std::vector<Lane> side = {{"side", {{0.005, 0.905}, {5.995, 0.905}}, 0.8}};
  EXPECT_TRUE(CheckLaneFlatness(InMemoryGridSource(floor), SingleLimit(3), side).value()[0].pass);
  FlatnessOptions tracks;
  tracks.tracks_per_lane = 3;
  const auto wide = CheckLaneFlatness(InMemoryGridSource(floor), SingleLimit(3), side, tracks);
  ASSERT_TRUE(wide.ok());
  EXPECT_FALSE((*wide)[0].pass);
  EXPECT_NEAR((*wide)[0].worst.offset_m, -0.4, 1e-9);
  EXPECT_EQ((*wide)[0].samples, 3 * 600);
}

TEST(LaneFlatnessTest, InterpolatedDistancesGetInterpolatedLimits) {
  const HeightGrid floor = DippedFloor(300, 50);
  const std::vector<Lane> lanes = {{"main", {{0.005, 0.505}, {5.995, 0.505}}, 0}};
  FlatnessOptions options;
  options.distances_m = {2.5};
  const auto reports =
      CheckLaneFlatness(InMemoryGridSource(floor), Din18202Table3(3), lanes, options);
  ASSERT_TRUE(reports.ok());
  EXPECT_TRUE((*reports)[0].pass);
  EXPECT_DOUBLE_EQ((*reports)[0].worst.distance_m, 2.5);
  EXPECT_NEAR((*reports)[0].worst.allowed_m, 0.007, 1e-12);
  EXPECT_NEAR((*reports)[0].worst.deviation_m, 0.004, 1e-6);
  EXPECT_EQ((*reports)[0].checks, 600 - 250);
}

TEST(LaneFlatnessTest, RejectsInvalidInput) {
  const HeightGrid floor = DippedFloor(300, 50);
  EXPECT_FALSE(CheckLaneFlatness(InMemoryGridSource(floor), LimitTable{"empty", {}}, {}).ok());
  EXPECT_FALSE(
      CheckLaneFlatness(InMemoryGridSource(floor), SingleLimit(3), {{"dot", {{1, 1}, {1, 1}}, 0}})
          .ok());
  FlatnessOptions options;
  options.tracks_per_lane = 0;
  EXPECT_FALSE(CheckLaneFlatness(InMemoryGridSource(floor), SingleLimit(3), {}, options).ok());
}

TEST(FloorFlatnessTest, WholeFloorFindsTheDipAsOneRegion) {
  // Profiles run along rows and columns 5, 15, 25, …: put the dip centre on row 55, column 305.
  const HeightGrid floor = DippedFloor(305, 55);
  const auto fail = CheckFloorFlatness(InMemoryGridSource(floor), SingleLimit(3));
  ASSERT_TRUE(fail.ok()) << fail.status();
  EXPECT_FALSE(fail->pass);
  EXPECT_GT(fail->checks, 0);
  EXPECT_GT(fail->failed_checks, 0);
  EXPECT_NEAR(fail->worst.deviation_m, 0.004, 1e-5);
  ASSERT_EQ(fail->regions.size(), 1u);
  const FlatnessRegion& region = fail->regions[0];
  EXPECT_EQ(region.id, 1);
  EXPECT_LE(region.box.min_x, 3.055);
  EXPECT_GE(region.box.max_x, 3.055);
  EXPECT_LE(region.box.min_y, 0.555);
  EXPECT_GE(region.box.max_y, 0.555);
  EXPECT_LT(region.box.max_x - region.box.min_x, 1.0);
  EXPECT_EQ(region.failed_checks, fail->failed_checks);
  EXPECT_NEAR(region.worst.excess_m, fail->worst.excess_m, 1e-12);

  const auto pass = CheckFloorFlatness(InMemoryGridSource(floor), SingleLimit(5));
  ASSERT_TRUE(pass.ok());
  EXPECT_TRUE(pass->pass);
  EXPECT_TRUE(pass->regions.empty());
  EXPECT_EQ(pass->checks, fail->checks);
}

// A 7 m × 6 m floor at 1 cm, larger than a 256-cell block both ways: a gentle slope, cosine dips
// and bumps 1 m across, some near the block borders, and holes without data.
HeightGrid LargeFloor() {
  GridFrame frame;
  frame.origin_x = -2.5;
  frame.origin_y = 1.25;
  frame.resolution = 0.01;
  frame.width = 700;
  frame.height = 600;
  HeightGrid grid(frame);
  struct Dip {
    int col, row;
    double depth_m;
  };
  const Dip dips[] = {
      {150, 150, -0.005}, {256, 400, 0.006}, {510, 250, -0.004}, {600, 530, 0.0045}};
  for (int row = 0; row < frame.height; ++row) {
    for (int col = 0; col < frame.width; ++col) {
      double z = 0.0004 * col * 0.01 + 0.0002 * row * 0.01;
      for (const Dip& dip : dips) {
        const double r = 0.01 * std::hypot(col - dip.col, row - dip.row);
        if (r < 0.5) z += dip.depth_m * 0.5 * (1 + std::cos(std::numbers::pi * r / 0.5));
      }
      grid.at(col, row) = static_cast<float>(z);
    }
  }
  for (int row = 300; row < 320; ++row) {
    for (int col = 50; col < 650; col += 3) grid.at(col, row) = HeightGrid::kNoData;
  }
  return grid;
}

void ExpectSameFinding(const FlatnessFinding& a, const FlatnessFinding& b) {
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.deviation_m, b.deviation_m);
  EXPECT_EQ(a.allowed_m, b.allowed_m);
  EXPECT_EQ(a.excess_m, b.excess_m);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.end, b.end);
  EXPECT_EQ(a.worst, b.worst);
  EXPECT_EQ(a.station_m, b.station_m);
  EXPECT_EQ(a.offset_m, b.offset_m);
}

TEST(FloorFlatnessTest, GridFileGivesTheInMemoryReportOnALargeFloor) {
  const HeightGrid floor = LargeFloor();
  const TempDir dir;
  const std::unique_ptr<GridFile> file = WriteGridFile(dir.path() + "/heights.f32", floor);
  ASSERT_NE(file, nullptr);
  const WindowRecorder recorder(*file);
  // Steps of 10 and 7 put profile columns at different places in the 256-column bands; 300 makes
  // every band hold a single profile column.
  for (const int step : {10, 7, 300}) {
    SCOPED_TRACE(step);
    FlatnessOptions options;
    options.floor_line_step_cells = step;
    const absl::StatusOr<FloorFlatnessReport> from_file =
        CheckFloorFlatness(recorder, Din18202Table3(4), options);
    ASSERT_TRUE(from_file.ok()) << from_file.status();
    const absl::StatusOr<FloorFlatnessReport> in_memory =
        CheckFloorFlatness(InMemoryGridSource(floor), Din18202Table3(4), options);
    ASSERT_TRUE(in_memory.ok()) << in_memory.status();
    EXPECT_FALSE(from_file->pass);
    EXPECT_EQ(from_file->pass, in_memory->pass);
    EXPECT_EQ(from_file->checks, in_memory->checks);
    EXPECT_EQ(from_file->failed_checks, in_memory->failed_checks);
    ExpectSameFinding(from_file->worst, in_memory->worst);
    ASSERT_EQ(from_file->regions.size(), in_memory->regions.size());
    if (step != 300) {
      EXPECT_GE(from_file->regions.size(), 4u);
    }
    for (size_t i = 0; i < from_file->regions.size(); ++i) {
      SCOPED_TRACE(i);
      const FlatnessRegion& a = from_file->regions[i];
      const FlatnessRegion& b = in_memory->regions[i];
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.box.min_col, b.box.min_col);
      EXPECT_EQ(a.box.min_row, b.box.min_row);
      EXPECT_EQ(a.box.max_col, b.box.max_col);
      EXPECT_EQ(a.box.max_row, b.box.max_row);
      EXPECT_EQ(a.cell_count, b.cell_count);
      EXPECT_EQ(a.area_m2, b.area_m2);
      EXPECT_EQ(a.failed_checks, b.failed_checks);
      ExpectSameFinding(a.worst, b.worst);
    }
  }
  EXPECT_LE(recorder.largest_window(), 256 * 256);
}

TEST(LaneFlatnessTest, GridFileGivesTheInMemoryReportAlongALongLane) {
  const HeightGrid floor = LargeFloor();
  const TempDir dir;
  const std::unique_ptr<GridFile> file = WriteGridFile(dir.path() + "/heights.f32", floor);
  ASSERT_NE(file, nullptr);
  const WindowRecorder recorder(*file);
  // Through the dips and the holes, with a sharp bend and a stretch outside the floor; the diagonal
  // runs through the centres of two dips.
  const std::vector<Lane> lanes = {
      {"loop", {{-2.0, 2.75}, {3.5, 2.75}, {1.0, 6.5}, {1.0, 8.0}}, 1.0},
      {"diagonal", {{-1.895, 2.505}, {3.505, 4.005}}, 0.3}};
  FlatnessOptions options;
  options.tracks_per_lane = 3;
  const absl::StatusOr<std::vector<LaneFlatnessReport>> from_file =
      CheckLaneFlatness(recorder, Din18202Table3(4), lanes, options);
  ASSERT_TRUE(from_file.ok()) << from_file.status();
  const absl::StatusOr<std::vector<LaneFlatnessReport>> in_memory =
      CheckLaneFlatness(InMemoryGridSource(floor), Din18202Table3(4), lanes, options);
  ASSERT_TRUE(in_memory.ok()) << in_memory.status();
  ASSERT_EQ(from_file->size(), 2u);
  ASSERT_EQ(in_memory->size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    const LaneFlatnessReport& a = (*from_file)[i];
    const LaneFlatnessReport& b = (*in_memory)[i];
    EXPECT_FALSE(a.pass);
    EXPECT_EQ(a.lane, b.lane);
    EXPECT_EQ(a.pass, b.pass);
    EXPECT_EQ(a.checks, b.checks);
    EXPECT_EQ(a.failed_checks, b.failed_checks);
    ExpectSameFinding(a.worst, b.worst);
    EXPECT_EQ(a.length_m, b.length_m);
    EXPECT_EQ(a.samples, b.samples);
    EXPECT_EQ(a.samples_without_data, b.samples_without_data);
  }
  // The loop leaves the floor (y > 7.25) and crosses the holes.
  EXPECT_GT((*from_file)[0].samples_without_data, 3 * 75);
  EXPECT_LE(recorder.largest_window(), 256 * 256);
}

}  // namespace
}  // namespace scanforge
