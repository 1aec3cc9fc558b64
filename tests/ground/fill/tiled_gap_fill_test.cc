#include "services/ground/fill/tiled_gap_fill.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/raster/grid_file.h"
#include "common/raster/grid_source.h"
#include "services/ground/fill/byte_grid_file.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

// 15 x 13 m at 1 cm: a floor sloping 1 % with a 4 mm swell, holes of every kind.
HeightGrid PunchedFloor() {
  GridFrame frame;
  frame.origin_x = 100;
  frame.origin_y = 50;
  frame.resolution = 0.01;
  frame.width = 1500;
  frame.height = 1300;
  HeightGrid grid(frame);
  for (int row = 0; row < frame.height; ++row) {
    for (int col = 0; col < frame.width; ++col) {
      const double x = col * 0.01, y = row * 0.01;
      grid.at(col, row) =
          static_cast<float>(2 + 0.01 * x + 0.004 * std::sin(x / 2) * std::cos(y / 3));
    }
  }
  auto punch = [&](int c0, int r0, int c1, int r1) {
    for (int r = r0; r < r1; ++r) {
      for (int c = c0; c < c1; ++c) grid.at(c, r) = HeightGrid::kNoData;
    }
  };
  // Pallet-sized holes on and across the 512-cell block borders (within the 128-cell halo).
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 5; ++j) {
      const int c = 60 + i * 240, r = 40 + j * 250;
      punch(c, r, c + 90 + 7 * i, r + 70 + 9 * j);
    }
  }
  punch(480, 470, 560, 560);  // on a block corner
  // A rack aisle's shadow far larger than a halo: 8 x 1.5 m across three blocks.
  punch(300, 900, 1100, 1050);
  punch(1450, 600, 1500, 700);  // open to the east border: stays empty
  return grid;
}

double Plane(const GridFrame& frame, int col, int row) {
  const double x = col * 0.01, y = row * 0.01;
  return 2 + 0.01 * x + 0.004 * std::sin(x / 2) * std::cos(y / 3);
}

TEST(TiledGapFillTest, MatchesTheWholeGridFillAndBoundsLargeGapsByTheOverview) {
  TempDir dir;
  const HeightGrid input = PunchedFloor();
  // The enclosed rule alone, so that the notch open to the border stays empty; the narrow-gap rule
  // block by block is narrow_gap_test.cc's.
  TiledGapFillOptions options;
  options.gaps.max_gap_width_m = 0;
  options.block_cells = 512;
  options.halo_cells = 128;
  HeightGrid whole = input;
  absl::StatusOr<GapFillStats> whole_stats = FillGaps(whole, options.gaps);
  ASSERT_TRUE(whole_stats.ok()) << whole_stats.status();

  absl::StatusOr<std::unique_ptr<GridFile>> out =
      GridFile::Create(dir.path() + "/filled.f32", input.frame());
  ASSERT_TRUE(out.ok());
  absl::StatusOr<std::unique_ptr<ByteGridFile>> provenance =
      ByteGridFile::Create(dir.path() + "/provenance.u8", input.frame());
  ASSERT_TRUE(provenance.ok());
  const InMemoryGridSource source(input);
  absl::StatusOr<GapFillStats> stats = FillGapsTiled(source, **out, **provenance, options);
  ASSERT_TRUE(stats.ok()) << stats.status();
  HeightGrid tiled(input.frame());
  ASSERT_TRUE((*out)->Read(0, 0, 1500, 1300, tiled.values().data()).ok());

  EXPECT_EQ(stats->cells_filled, whole_stats->cells_filled);
  EXPECT_EQ(stats->cells_left_empty, whole_stats->cells_left_empty);
  EXPECT_EQ(stats->cells_left_empty, 50 * 100);
  double worst_small = 0, worst_large = 0, worst_large_truth = 0;
  for (int row = 0; row < 1300; ++row) {
    for (int col = 0; col < 1500; ++col) {
      if (input.has(col, row)) {
        ASSERT_EQ(tiled.at(col, row), input.at(col, row));
        continue;
      }
      ASSERT_EQ(std::isnan(tiled.at(col, row)), std::isnan(whole.at(col, row)))
          << col << ", " << row;
      if (std::isnan(whole.at(col, row))) continue;
      const double diff = std::abs(tiled.at(col, row) - whole.at(col, row));
      const bool large = col >= 300 && col < 1100 && row >= 900 && row < 1050;
      (large ? worst_large : worst_small) = std::max(large ? worst_large : worst_small, diff);
      if (large) {
        worst_large_truth = std::max(worst_large_truth,
                                     std::abs(tiled.at(col, row) - Plane(input.frame(), col, row)));
      }
    }
  }
  // Gaps within their block's window: the same linear system as on the whole grid.
  EXPECT_LT(worst_small, 2e-6);
  // The large one follows the overview at its windows' edges: within 0.1 mm of the whole grid's
  // membrane, and within a millimetre of the floor.
  EXPECT_LT(worst_large, 1e-4);
  EXPECT_LT(worst_large_truth, 1e-3);
  std::printf("tiled vs whole: small gaps %.2g m, large gap %.2g m (vs floor %.2g m)\n",
              worst_small, worst_large, worst_large_truth);
}

TEST(TiledGapFillTest, RejectsAnOutputOfAnotherFrame) {
  TempDir dir;
  const HeightGrid input = PunchedFloor();
  GridFrame other = input.frame();
  other.width -= 1;
  absl::StatusOr<std::unique_ptr<GridFile>> out = GridFile::Create(dir.path() + "/o.f32", other);
  ASSERT_TRUE(out.ok());
  absl::StatusOr<std::unique_ptr<ByteGridFile>> provenance =
      ByteGridFile::Create(dir.path() + "/p.u8", input.frame());
  ASSERT_TRUE(provenance.ok());
  EXPECT_EQ(FillGapsTiled(InMemoryGridSource(input), **out, **provenance, TiledGapFillOptions())
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
  absl::StatusOr<std::unique_ptr<GridFile>> right =
      GridFile::Create(dir.path() + "/r.f32", input.frame());
  absl::StatusOr<std::unique_ptr<ByteGridFile>> wrong =
      ByteGridFile::Create(dir.path() + "/w.u8", other);
  ASSERT_TRUE(right.ok() && wrong.ok());
  EXPECT_EQ(FillGapsTiled(InMemoryGridSource(input), **right, **wrong, TiledGapFillOptions())
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace scanforge
