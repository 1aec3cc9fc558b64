// The narrow-gap rule: the closing (gap_closing.h) against a brute-force one, and the fill of a
// sparse scan's rings, whole and block by block, with the provenance codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "common/raster/grid_file.h"
#include "common/raster/grid_source.h"
#include "services/ground/fill/byte_grid_file.h"
#include "services/ground/fill/gap_closing.h"
#include "services/ground/fill/gap_fill.h"
#include "services/ground/fill/provenance.h"
#include "services/ground/fill/tiled_gap_fill.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

double Plane(double x, double y) { return 1 + 0.01 * x + 0.005 * y; }

GridFrame Frame(double side_m, double resolution) {
  GridFrame frame;
  frame.origin_x = 20;
  frame.origin_y = -5;
  frame.resolution = resolution;
  frame.width = frame.height = static_cast<int>(std::lround(side_m / resolution));
  return frame;
}

// One station's floor on a sparse scan: 12 x 12 m, the station at the centre; rings of measured
// cells from its 0.9 m blind disk out to kOuterRadius, 10 cm apart near it and 50 cm apart at the
// outside; a 6 cm occlusion corridor from the station to the grid's east edge and a 30 cm shadow
// north beyond 3 m cut every ring, so no gap is enclosed. Heights on a tilted plane.
constexpr double kSide = 12;
constexpr double kOuterRadius = 5.5;

std::vector<double> RingRadii() {
  std::vector<double> radii;
  for (double r = 0.9; r < kOuterRadius - 0.1;) {
    radii.push_back(r);
    r += 0.1 + 0.4 * std::min(1.0, (r - 0.9) / (kOuterRadius - 0.9 - 0.5));
  }
  radii.push_back(kOuterRadius);  // 15 cm past the last one
  return radii;
}

HeightGrid Rings(double resolution) {
  const GridFrame frame = Frame(kSide, resolution);
  const double cx = frame.origin_x + kSide / 2, cy = frame.origin_y + kSide / 2;
  const std::vector<double> radii = RingRadii();
  HeightGrid grid(frame);
  for (int row = 0; row < frame.height; ++row) {
    for (int col = 0; col < frame.width; ++col) {
      const double x = frame.CenterX(col), y = frame.CenterY(row);
      const double dx = x - cx, dy = y - cy, d = std::hypot(dx, dy);
      if (dx > 0 && std::abs(dy) < 0.03) continue;  // occlusion corridor
      if (dy > 3 && std::abs(dx) < 0.15) continue;  // shadow of a column
      for (double r : radii) {
        if (std::abs(d - r) < 0.75 * resolution) grid.at(col, row) = Plane(x, y);
      }
    }
  }
  return grid;
}

double DistanceFromStation(const GridFrame& frame, int col, int row) {
  return std::hypot(frame.CenterX(col) - (frame.origin_x + kSide / 2),
                    frame.CenterY(row) - (frame.origin_y + kSide / 2));
}

// The closing's added cells by its definition, with no distance transform: dilate the measured
// cells by every offset of the disk, over the grid and the plane within the disk's reach around
// it, then keep the cells whose whole disk lies in the dilation.
std::vector<uint8_t> BruteForceNarrow(const HeightGrid& grid, double radius) {
  const int reach = static_cast<int>(std::floor(radius));
  std::vector<std::pair<int, int>> disk;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx * dx + dy * dy <= radius * radius) disk.emplace_back(dx, dy);
    }
  }
  const int w = grid.width(), h = grid.height(), pad = reach;
  const int pw = w + 2 * pad, ph = h + 2 * pad;
  std::vector<uint8_t> dilated(static_cast<size_t>(pw) * ph, 0);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      if (!grid.has(col, row)) continue;
      for (const auto& [dx, dy] : disk) {
        dilated[static_cast<size_t>(row + pad + dy) * pw + col + pad + dx] = 1;
      }
    }
  }
  std::vector<uint8_t> narrow(static_cast<size_t>(w) * h, 0);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      if (grid.has(col, row)) continue;
      bool closed = true;
      for (const auto& [dx, dy] : disk) {
        closed = closed && dilated[static_cast<size_t>(row + pad + dy) * pw + col + pad + dx];
      }
      narrow[static_cast<size_t>(row) * w + col] = closed;
    }
  }
  return narrow;
}

TEST(NarrowGapFillTest, ClosingMatchesABruteForceOneWholeAndBlockByBlock) {
  const HeightGrid grid = Rings(0.05);  // 240 x 240 cells
  const InMemoryGridSource source(grid);
  const GridFrame& f = grid.frame();
  for (const double radius : {20.0, 7.5, 3.2}) {  // 2 m at 5 cm, and radii between cells
    const std::vector<uint8_t> truth = BruteForceNarrow(grid, radius);
    int64_t added = 0;
    for (uint8_t n : truth) added += n;
    EXPECT_GT(added, 1000) << radius;
    absl::StatusOr<std::vector<uint8_t>> whole =
        NarrowGapCells(source, {0, 0, f.width, f.height}, radius);
    ASSERT_TRUE(whole.ok()) << whole.status();
    EXPECT_EQ(*whole, truth) << radius;
    // Blocks of odd sizes, some at the grid's edges, some smaller than the halo.
    for (const GridBlock& block : GridBlocks(f, 37)) {
      absl::StatusOr<std::vector<uint8_t>> part = NarrowGapCells(source, block, radius);
      ASSERT_TRUE(part.ok());
      for (int r = 0; r < block.rows; ++r) {
        for (int c = 0; c < block.cols; ++c) {
          ASSERT_EQ((*part)[static_cast<size_t>(r) * block.cols + c],
                    truth[static_cast<size_t>(block.row0 + r) * f.width + block.col0 + c])
              << radius << ": " << block.col0 + c << ", " << block.row0 + r;
        }
      }
    }
  }
  EXPECT_FALSE(NarrowGapCells(source, {0, 0, 1, 1}, -1).ok());
}

TEST(NarrowGapFillTest, RingsAreFilledUpToTheOutermostRing) {
  HeightGrid grid = Rings(0.01);  // 1200 x 1200 cells
  const HeightGrid input = grid;
  const GridFrame& f = grid.frame();
  // The old rule alone fills nothing: every gap runs out to the border.
  GapFillOptions enclosed_only;
  enclosed_only.max_gap_width_m = 0;
  HeightGrid unfilled = grid;
  absl::StatusOr<GapFillStats> before = FillGaps(unfilled, enclosed_only);
  ASSERT_TRUE(before.ok());
  EXPECT_EQ(before->holes_found, 0);
  EXPECT_EQ(before->cells_filled, 0);

  std::vector<uint8_t> provenance;
  absl::StatusOr<GapFillStats> stats = FillGaps(grid, GapFillOptions(), &provenance);
  ASSERT_TRUE(stats.ok()) << stats.status();
  ASSERT_EQ(provenance.size(), static_cast<size_t>(f.cells()));
  int64_t inside = 0, inside_with_value = 0, codes[4] = {0, 0, 0, 0};
  double worst = 0;
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      const size_t i = static_cast<size_t>(row) * f.width + col;
      const uint8_t code = provenance[i];
      ASSERT_LE(code, 3);
      ++codes[code];
      ASSERT_EQ(code == kProvenanceMeasured, input.has(col, row));
      ASSERT_EQ(code == kProvenanceNoData, !grid.has(col, row));
      const double d = DistanceFromStation(f, col, row);
      if (d < kOuterRadius) {
        ++inside;
        inside_with_value += grid.has(col, row);
      }
      // Nothing beyond the outermost ring's outline (its cells reach 0.75 cells past it).
      if (d > kOuterRadius + f.resolution) {
        ASSERT_FALSE(grid.has(col, row)) << col << ", " << row;
      }
      if (code == kProvenanceInterpolated) {
        worst =
            std::max(worst, std::abs(grid.at(col, row) - Plane(f.CenterX(col), f.CenterY(row))));
      }
    }
  }
  EXPECT_GE(inside_with_value, inside * 99 / 100);
  std::printf(
      "rings: %lld of %lld cells inside the outer ring hold a value, %lld interpolated; "
      "worst %.3g mm from the plane\n",
      static_cast<long long>(inside_with_value), static_cast<long long>(inside),
      static_cast<long long>(codes[2]), worst * 1e3);
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(codes[kProvenanceFilled], 0);  // no enclosed gap
  EXPECT_EQ(stats->cells_measured, codes[kProvenanceMeasured]);
  EXPECT_EQ(stats->cells_interpolated, codes[kProvenanceInterpolated]);
  EXPECT_EQ(stats->cells_filled, codes[kProvenanceInterpolated]);
  EXPECT_EQ(stats->cells_left_empty, codes[kProvenanceNoData]);
  // The station's blind disk (no data within 0.9 m) is filled whole.
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      if (DistanceFromStation(f, col, row) < 0.85) {
        ASSERT_TRUE(grid.has(col, row));
      }
    }
  }
}

TEST(NarrowGapFillTest, BlockByBlockMatchesTheWholeGridOnRings) {
  TempDir dir;
  const HeightGrid input = Rings(0.01);
  HeightGrid whole = input;
  std::vector<uint8_t> whole_codes;
  absl::StatusOr<GapFillStats> whole_stats = FillGaps(whole, GapFillOptions(), &whole_codes);
  ASSERT_TRUE(whole_stats.ok());

  absl::StatusOr<std::unique_ptr<GridFile>> out =
      GridFile::Create(dir.path() + "/filled.f32", input.frame());
  absl::StatusOr<std::unique_ptr<ByteGridFile>> provenance =
      ByteGridFile::Create(dir.path() + "/provenance.u8", input.frame());
  ASSERT_TRUE(out.ok() && provenance.ok());
  TiledGapFillOptions options;  // the job's: 512-cell blocks, 256-cell halo
  absl::StatusOr<GapFillStats> stats =
      FillGapsTiled(InMemoryGridSource(input), **out, **provenance, options);
  ASSERT_TRUE(stats.ok()) << stats.status();
  const GridFrame& f = input.frame();
  HeightGrid tiled(f);
  ASSERT_TRUE((*out)->Read(0, 0, f.width, f.height, tiled.values().data()).ok());
  std::vector<uint8_t> codes(f.cells());
  ASSERT_TRUE((*provenance)->Read(0, 0, f.width, f.height, codes.data()).ok());

  EXPECT_EQ(codes, whole_codes);
  EXPECT_EQ(stats->cells_measured, whole_stats->cells_measured);
  EXPECT_EQ(stats->cells_interpolated, whole_stats->cells_interpolated);
  EXPECT_EQ(stats->cells_filled, whole_stats->cells_filled);
  EXPECT_EQ(stats->cells_left_empty, whole_stats->cells_left_empty);
  double worst = 0, worst_truth = 0;
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      ASSERT_EQ(tiled.has(col, row), whole.has(col, row));
      if (!tiled.has(col, row) || input.has(col, row)) continue;
      worst =
          std::max(worst, static_cast<double>(std::abs(tiled.at(col, row) - whole.at(col, row))));
      worst_truth = std::max(worst_truth,
                             std::abs(tiled.at(col, row) - Plane(f.CenterX(col), f.CenterY(row))));
    }
  }
  // One gap spans every window: it follows the overview at their edges.
  std::printf("rings tiled vs whole: %.2g m (vs plane %.2g m)\n", worst, worst_truth);
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(worst_truth, 1e-3);
}

// A floor at 5 cm with two bays open to the border, 4 m deep: 2.5 m wide on the west (wider than
// max_gap_width_m), 1.5 m wide on the east; and an enclosed 3 x 3 m hole.
HeightGrid Bays() {
  const GridFrame frame = Frame(12, 0.05);
  HeightGrid grid(frame);
  for (int row = 0; row < frame.height; ++row) {
    for (int col = 0; col < frame.width; ++col) {
      const bool west = col < 80 && row >= 20 && row < 70;
      const bool east = col >= 160 && row >= 160 && row < 190;
      const bool hole = col >= 100 && col < 160 && row >= 80 && row < 140;
      if (!west && !east && !hole) {
        grid.at(col, row) = Plane(frame.CenterX(col), frame.CenterY(row));
      }
    }
  }
  return grid;
}

TEST(NarrowGapFillTest, GapsWiderThanTheWidthStayEmptyAtTheBorderAndAreFilledEnclosed) {
  HeightGrid grid = Bays();
  const HeightGrid input = grid;
  std::vector<uint8_t> codes;
  ASSERT_TRUE(FillGaps(grid, GapFillOptions(), &codes).ok());
  const std::vector<uint8_t> narrow = BruteForceNarrow(input, 20);  // 2 m at 5 cm
  const int w = grid.width();
  int64_t west_filled = 0, east_empty_deep = 0, east_filled = 0;
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < w; ++col) {
      const size_t i = static_cast<size_t>(row) * w + col;
      const bool hole = col >= 100 && col < 160 && row >= 80 && row < 140;
      if (input.has(col, row)) continue;
      if (hole) {
        // Enclosed: filled whole; interpolated where the closing covers it (its corners).
        ASSERT_EQ(codes[i], narrow[i] ? kProvenanceInterpolated : kProvenanceFilled);
        continue;
      }
      // Open to the border: exactly the closing's cells.
      ASSERT_EQ(codes[i], narrow[i] ? kProvenanceInterpolated : kProvenanceNoData)
          << col << ", " << row;
      if (col < 80) west_filled += grid.has(col, row);
      if (col >= 160) {
        east_filled += grid.has(col, row);
        east_empty_deep += col < 230 && !grid.has(col, row);  // deeper than 0.5 m
      }
    }
  }
  // The wide bay gets only its two inner corners, 2 (1 - π/4) (1 m)² = 0.43 m² (172 cells, a few
  // more on the 5 cm grid); the narrow one is filled but for its mouth.
  std::printf("bays: west %lld of 4000 cells filled, east %lld of 2400\n",
              static_cast<long long>(west_filled), static_cast<long long>(east_filled));
  EXPECT_LT(west_filled, 250);
  EXPECT_EQ(east_empty_deep, 0);
  EXPECT_LT(east_filled, 2400);
  EXPECT_EQ(codes[static_cast<size_t>(110) * w + 130], kProvenanceFilled);  // the hole's centre

  // The enclosed rule keeps its area limit: over it, the hole stays empty, corners included.
  HeightGrid limited = input;
  GapFillOptions options;
  options.max_hole_area_m2 = 4;
  ASSERT_TRUE(FillGaps(limited, options, &codes).ok());
  for (int row = 80; row < 140; ++row) {
    for (int col = 100; col < 160; ++col) ASSERT_FALSE(limited.has(col, row));
  }
}

TEST(NarrowGapFillTest, RejectsABadWidthNamingIt) {
  HeightGrid grid = Bays();
  GapFillOptions options;
  options.max_gap_width_m = -1;
  const absl::Status status = FillGaps(grid, options).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("max_gap_width_m"), std::string::npos) << status;
}

}  // namespace
}  // namespace scanforge
