#include "services/ground/fill/gap_fill.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "absl/status/status.h"
#include "common/raster/height_grid.h"

namespace scanforge {
namespace {

using Surface = std::function<double(double x, double y)>;
using CellPredicate = std::function<bool(int col, int row)>;

HeightGrid MakeGrid(int width, int height, double resolution, const Surface& surface,
                    double origin_x = 0, double origin_y = 0) {
  GridFrame frame;
  frame.origin_x = origin_x;
  frame.origin_y = origin_y;
  frame.resolution = resolution;
  frame.width = width;
  frame.height = height;
  HeightGrid grid(frame);
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      grid.at(col, row) = static_cast<float>(surface(frame.CenterX(col), frame.CenterY(row)));
    }
  }
  return grid;
}

// Sets the cells for which `hole` holds to no data; returns how many.
int64_t Punch(HeightGrid& grid, const CellPredicate& hole) {
  int64_t count = 0;
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      if (hole(col, row)) {
        grid.at(col, row) = HeightGrid::kNoData;
        ++count;
      }
    }
  }
  return count;
}

CellPredicate Rectangle(int col0, int row0, int cols, int rows) {
  return [=](int col, int row) {
    return col >= col0 && col < col0 + cols && row >= row0 && row < row0 + rows;
  };
}

// Largest |grid - surface| over the cells where `mask` holds (all of them must hold data).
double MaxError(const HeightGrid& grid, const Surface& surface, const CellPredicate& mask) {
  double worst = 0;
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      if (!mask(col, row)) continue;
      EXPECT_TRUE(grid.has(col, row)) << col << "," << row;
      const double truth = surface(grid.frame().CenterX(col), grid.frame().CenterY(row));
      worst = std::max(worst, std::abs(grid.at(col, row) - truth));
    }
  }
  return worst;
}

// Every cell that held data in `before` holds the identical bit pattern in `after`.
void ExpectDataUntouched(const HeightGrid& before, const HeightGrid& after) {
  ASSERT_EQ(before.values().size(), after.values().size());
  int64_t changed = 0;
  for (size_t i = 0; i < before.values().size(); ++i) {
    if (std::isnan(before.values()[i])) continue;
    if (std::bit_cast<uint32_t>(before.values()[i]) != std::bit_cast<uint32_t>(after.values()[i])) {
      ++changed;
    }
  }
  EXPECT_EQ(changed, 0);
}

int64_t CountNoData(const HeightGrid& grid) {
  return std::count_if(grid.values().begin(), grid.values().end(),
                       [](float v) { return std::isnan(v); });
}

// A tilted floor in world coordinates (2 % and -1.5 % slopes, 12 m above the datum).
const Surface kPlane = [](double x, double y) {
  return 12.3 + 0.02 * (x - 100) - 0.015 * (y - 200);
};

TEST(GapFillTest, TiltedPlaneIsReproducedInRectangularHole) {
  HeightGrid grid = MakeGrid(300, 200, 0.01, kPlane, 100, 200);
  const CellPredicate hole = Rectangle(50, 40, 200, 120);  // 2 m x 1.2 m
  ASSERT_EQ(Punch(grid, hole), 24000);
  const HeightGrid before = grid;

  absl::StatusOr<GapFillStats> stats = FillGaps(grid, GapFillOptions{});
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 1);
  EXPECT_EQ(stats->holes_filled, 1);
  EXPECT_EQ(stats->cells_filled, 24000);
  EXPECT_EQ(stats->cells_left_empty, 0);
  EXPECT_GE(stats->max_iterations, 1);
  EXPECT_LT(stats->max_iterations, GapFillOptions{}.max_iterations);  // converged
  EXPECT_EQ(CountNoData(grid), 0);
  EXPECT_LT(MaxError(grid, kPlane, hole), 1e-4);
  ExpectDataUntouched(before, grid);
}

TEST(GapFillTest, TiltedPlaneIsReproducedInIrregularHoles) {
  HeightGrid grid = MakeGrid(400, 300, 0.01, kPlane, 100, 200);
  // An L-shaped rack shadow, a ring around a column (data inside the ring), a one-cell-wide
  // diagonal staircase and a single cell.
  const CellPredicate l_shape = [](int c, int r) {
    return (c >= 20 && c < 200 && r >= 20 && r < 60) || (c >= 20 && c < 60 && r >= 20 && r < 200);
  };
  const CellPredicate ring = [](int c, int r) {
    const double d = std::hypot(c - 300.0, r - 200.0);
    return d >= 20 && d < 60;
  };
  const CellPredicate staircase = [](int c, int r) {
    return c >= 100 && c < 180 && (r - 100 == c - 100 || r - 100 == c - 101);
  };
  const CellPredicate single = Rectangle(380, 20, 1, 1);
  const CellPredicate any = [&](int c, int r) {
    return l_shape(c, r) || ring(c, r) || staircase(c, r) || single(c, r);
  };
  const int64_t punched = Punch(grid, any);
  const HeightGrid before = grid;

  absl::StatusOr<GapFillStats> stats = FillGaps(grid, GapFillOptions{});
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 4);
  EXPECT_EQ(stats->holes_filled, 4);
  EXPECT_EQ(stats->cells_filled, punched);
  EXPECT_EQ(stats->cells_left_empty, 0);
  EXPECT_LT(MaxError(grid, kPlane, any), 1e-4);
  ExpectDataUntouched(before, grid);
}

// The discrete membrane u of a gap satisfies Laplace(u) = 0 with u = f on the data cells around
// it, so the error e = f - u solves Laplace(e) = Laplace(f), e = 0 there. With L = max|Laplace f|
// over the gap and R the largest distance from a centre point to a data cell bordering the gap,
// e ± L/4 (R² - r²) is sub-/superharmonic and >= / <= 0 on the boundary, so by the discrete
// maximum principle |e| <= L R² / 4 everywhere in the gap (the 5-point Laplacian is exact on
// quadratics, so for a paraboloid this is the discrete bound itself).
struct BoundaryRadii {
  double min = std::numeric_limits<double>::infinity();
  double max = 0;
};

BoundaryRadii RadiiOfDataAround(const HeightGrid& grid, double cx, double cy) {
  BoundaryRadii radii;
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      if (!grid.has(col, row)) continue;
      const bool borders_gap = (col > 0 && !grid.has(col - 1, row)) ||
                               (col + 1 < grid.width() && !grid.has(col + 1, row)) ||
                               (row > 0 && !grid.has(col, row - 1)) ||
                               (row + 1 < grid.height() && !grid.has(col, row + 1));
      if (!borders_gap) continue;
      const double d = std::hypot(grid.frame().CenterX(col) - cx, grid.frame().CenterY(row) - cy);
      radii.min = std::min(radii.min, d);
      radii.max = std::max(radii.max, d);
    }
  }
  return radii;
}

TEST(GapFillTest, ParaboloidInDiscHoleMeetsMaximumPrincipleBound) {
  // A 5 mm deep dish: f = a r² with a = 0.02 / m, Laplace(f) = 4a; disc hole of 0.5 m radius.
  constexpr double kA = 0.02;
  constexpr double kCx = 1.0, kCy = 0.75;
  const Surface dish = [](double x, double y) {
    return 3.0 + kA * ((x - kCx) * (x - kCx) + (y - kCy) * (y - kCy));
  };
  HeightGrid grid = MakeGrid(200, 150, 0.01, dish);
  const CellPredicate hole = [&](int c, int r) {
    return std::hypot(grid.frame().CenterX(c) - kCx, grid.frame().CenterY(r) - kCy) < 0.5;
  };
  Punch(grid, hole);
  const BoundaryRadii radii = RadiiOfDataAround(grid, kCx, kCy);
  ASSERT_GT(radii.max, 0.5);
  ASSERT_LT(radii.max, 0.52);

  ASSERT_TRUE(FillGaps(grid, GapFillOptions{}).ok());
  const double bound = kA * radii.max * radii.max;  // L R² / 4 with L = 4a
  const double worst = MaxError(grid, dish, hole);
  EXPECT_LE(worst, bound + 1e-6);
  // Here the bound is nearly attained at the centre: the membrane sits between the lowest and
  // the highest boundary value, a r_min² ... a r_max², while the dish is 0 deep there.
  const double centre_error = std::abs(grid.at(100, 75) - dish(1.005, 0.755));
  EXPECT_GE(centre_error, kA * radii.min * radii.min - 1e-5);
  EXPECT_LE(centre_error, bound + 1e-6);
}

TEST(GapFillTest, GaussianBumpInSquareHoleMeetsMaximumPrincipleBound) {
  // A 3 mm bump of 0.2 m sigma on a tilted floor; |Laplace f| <= 2 A / sigma², reached at its
  // top. The plane part is reproduced exactly and does not enter the bound.
  constexpr double kAmp = 0.003, kSigma = 0.2;
  const Surface bump = [](double x, double y) {
    const double r2 = (x - 1.3) * (x - 1.3) + (y - 1.1) * (y - 1.1);
    return 0.5 + 0.01 * x + 0.005 * y + kAmp * std::exp(-r2 / (2 * kSigma * kSigma));
  };
  HeightGrid grid = MakeGrid(260, 220, 0.01, bump);
  const CellPredicate hole = Rectangle(80, 60, 100, 100);  // cells 0.80 .. 1.80 m, 0.60 .. 1.60 m
  Punch(grid, hole);
  const BoundaryRadii radii = RadiiOfDataAround(grid, 1.3, 1.1);
  const HeightGrid before = grid;

  ASSERT_TRUE(FillGaps(grid, GapFillOptions{}).ok());
  const double laplacian_bound = 2 * kAmp / (kSigma * kSigma);
  // 1 % slack for the 5-point Laplacian's O(h²) deviation from the continuous one.
  const double bound = 1.01 * laplacian_bound * radii.max * radii.max / 4;
  const double worst = MaxError(grid, bump, hole);
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.5 * kAmp);  // a membrane cannot rebuild a bump it does not see
  ExpectDataUntouched(before, grid);
}

TEST(GapFillTest, BorderComponentsAreLeftEmptyUnlessAsked) {
  // A floor sloping to the north only, so the zero-slope edge at the west border is exact.
  const Surface ramp = [](double x, double y) { return 1.0 + 0.02 * y; };
  HeightGrid grid = MakeGrid(120, 100, 0.01, ramp);
  const CellPredicate west = Rectangle(0, 30, 25, 40);    // touches the west border
  const CellPredicate inner = Rectangle(60, 20, 30, 30);  // interior
  ASSERT_EQ(Punch(grid, west), 1000);
  ASSERT_EQ(Punch(grid, inner), 900);
  const HeightGrid before = grid;

  // The enclosed rule alone: the narrow-gap rule would close the 25 cm notch (narrow_gap_test.cc).
  GapFillOptions enclosed_only;
  enclosed_only.max_gap_width_m = 0;
  HeightGrid filled = grid;
  absl::StatusOr<GapFillStats> stats = FillGaps(filled, enclosed_only);
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 1);
  EXPECT_EQ(stats->holes_filled, 1);
  EXPECT_EQ(stats->cells_filled, 900);
  EXPECT_EQ(stats->cells_left_empty, 1000);
  for (int row = 0; row < filled.height(); ++row) {
    for (int col = 0; col < filled.width(); ++col) {
      EXPECT_EQ(filled.has(col, row), !west(col, row)) << col << "," << row;
    }
  }
  EXPECT_LT(MaxError(filled, ramp, inner), 1e-4);
  ExpectDataUntouched(before, filled);

  GapFillOptions options;
  options.fill_border_holes = true;
  stats = FillGaps(grid, options);
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 2);
  EXPECT_EQ(stats->holes_filled, 2);
  EXPECT_EQ(stats->cells_filled, 1900);
  EXPECT_EQ(stats->cells_left_empty, 0);
  EXPECT_LT(MaxError(grid, ramp, west), 1e-4);
  ExpectDataUntouched(before, grid);
}

TEST(GapFillTest, BorderFillStaysWithinSurroundingData) {
  // Zero-slope edges cannot reproduce a slope across the border, but the maximum principle
  // still keeps the fill between the lowest and highest data values around it.
  HeightGrid grid = MakeGrid(80, 60, 0.01, kPlane);
  const CellPredicate corner = Rectangle(50, 30, 30, 30);  // north-east corner
  Punch(grid, corner);
  float low = std::numeric_limits<float>::infinity(), high = -low;
  for (float v : grid.values()) {
    if (!std::isnan(v)) low = std::min(low, v), high = std::max(high, v);
  }
  GapFillOptions options;
  options.fill_border_holes = true;
  absl::StatusOr<GapFillStats> stats = FillGaps(grid, options);
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->cells_filled, 900);
  for (int row = 30; row < 60; ++row) {
    for (int col = 50; col < 80; ++col) {
      EXPECT_GE(grid.at(col, row), low);
      EXPECT_LE(grid.at(col, row), high);
    }
  }
}

TEST(GapFillTest, MaxHoleAreaIsRespected) {
  HeightGrid grid = MakeGrid(100, 100, 0.01, kPlane);
  const CellPredicate small = Rectangle(10, 10, 10, 10);  // 0.01 m² exactly
  const CellPredicate large = Rectangle(50, 50, 20, 20);  // 0.04 m²
  Punch(grid, small);
  Punch(grid, large);
  GapFillOptions options;
  options.max_hole_area_m2 = 0.01;
  absl::StatusOr<GapFillStats> stats = FillGaps(grid, options);
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 2);
  EXPECT_EQ(stats->holes_filled, 1);
  EXPECT_EQ(stats->cells_filled, 100);
  EXPECT_EQ(stats->cells_left_empty, 400);
  EXPECT_LT(MaxError(grid, kPlane, small), 1e-4);
  for (int row = 50; row < 70; ++row) {
    for (int col = 50; col < 70; ++col) EXPECT_FALSE(grid.has(col, row));
  }
  options.max_hole_area_m2 = 0.0099;
  stats = FillGaps(grid, options);  // the small one is filled already
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 1);
  EXPECT_EQ(stats->holes_filled, 0);
  EXPECT_EQ(stats->cells_left_empty, 400);
}

TEST(GapFillTest, CountsManySmallHolesExactly) {
  HeightGrid grid = MakeGrid(200, 200, 0.01, kPlane);
  // 100 single cells, 36 3x3 squares, and two diagonal neighbours (two 4-connected components).
  int64_t punched = 0;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) punched += Punch(grid, Rectangle(5 + 10 * i, 5 + 10 * j, 1, 1));
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      punched += Punch(grid, Rectangle(110 + 14 * i, 110 + 14 * j, 3, 3));
    }
  }
  punched += Punch(grid, Rectangle(150, 20, 1, 1)) + Punch(grid, Rectangle(151, 21, 1, 1));
  ASSERT_EQ(punched, 100 + 36 * 9 + 2);
  const HeightGrid before = grid;
  absl::StatusOr<GapFillStats> stats = FillGaps(grid, GapFillOptions{});
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 138);
  EXPECT_EQ(stats->holes_filled, 138);
  EXPECT_EQ(stats->cells_filled, punched);
  EXPECT_EQ(stats->cells_left_empty, 0);
  EXPECT_LT(MaxError(grid, kPlane, [](int, int) { return true; }), 1e-4);
  ExpectDataUntouched(before, grid);
}

TEST(GapFillTest, TwoMetreHoleAtOneCentimetreIsFast) {
  const Surface floor = [](double x, double y) {
    return 0.2 + 0.01 * x - 0.02 * y + 0.002 * std::sin(3 * x) * std::cos(2 * y);
  };
  HeightGrid grid = MakeGrid(300, 300, 0.01, floor);
  Punch(grid, Rectangle(50, 50, 200, 200));
  absl::StatusOr<GapFillStats> stats = FillGaps(grid, GapFillOptions{});
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->cells_filled, 40000);
  EXPECT_LT(stats->seconds, 1.0);
  EXPECT_LT(stats->max_iterations, 40);
  // Curvature 0.002 * 13 / m² at most, R = 1.425 m: |e| <= 0.026 * 1.425² / 4 = 13.2 mm (loose).
  EXPECT_LT(MaxError(grid, floor, Rectangle(50, 50, 200, 200)), 0.0132);
}

TEST(GapFillTest, SingleRowIsFilledLinearlyWhenBordersAreAllowed) {
  // In a 1 x N grid every cell is on the border; the membrane reduces to linear interpolation.
  const Surface line = [](double x, double) { return 2.0 + 0.3 * x * x; };
  for (const bool transpose : {false, true}) {
    HeightGrid grid = transpose
                          ? MakeGrid(1, 12, 0.1, [&](double x, double y) { return line(y, x); })
                          : MakeGrid(12, 1, 0.1, line);
    for (int i = 3; i < 9; ++i) (transpose ? grid.at(0, i) : grid.at(i, 0)) = HeightGrid::kNoData;
    HeightGrid untouched = grid;
    absl::StatusOr<GapFillStats> stats = FillGaps(untouched, GapFillOptions{});
    ASSERT_TRUE(stats.ok()) << stats.status();
    EXPECT_EQ(stats->holes_found, 0);
    EXPECT_EQ(stats->cells_left_empty, 6);

    GapFillOptions options;
    options.fill_border_holes = true;
    stats = FillGaps(grid, options);
    ASSERT_TRUE(stats.ok()) << stats.status();
    EXPECT_EQ(stats->holes_filled, 1);
    EXPECT_EQ(stats->cells_filled, 6);
    const double z2 = line(0.25, 0), z9 = line(0.95, 0);
    for (int i = 3; i < 9; ++i) {
      const double expected = z2 + (z9 - z2) * (i - 2) / 7.0;
      EXPECT_NEAR(transpose ? grid.at(0, i) : grid.at(i, 0), expected, 1e-5) << i;
    }
  }
}

TEST(GapFillTest, DegenerateGrids) {
  // Empty frame.
  HeightGrid empty;
  absl::StatusOr<GapFillStats> stats = FillGaps(empty, GapFillOptions{});
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 0);
  EXPECT_EQ(stats->cells_filled, 0);

  // No holes: nothing changes.
  HeightGrid full = MakeGrid(50, 40, 0.05, kPlane);
  const HeightGrid full_before = full;
  stats = FillGaps(full, GapFillOptions{});
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 0);
  EXPECT_EQ(stats->cells_left_empty, 0);
  ExpectDataUntouched(full_before, full);

  // All no data: one border component, nothing to fill from even when allowed.
  GridFrame frame;
  frame.width = 30;
  frame.height = 20;
  HeightGrid blank(frame);
  stats = FillGaps(blank, GapFillOptions{});
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 0);
  EXPECT_EQ(stats->cells_left_empty, 600);
  GapFillOptions options;
  options.fill_border_holes = true;
  stats = FillGaps(blank, options);
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_found, 1);
  EXPECT_EQ(stats->holes_filled, 0);
  EXPECT_EQ(stats->cells_left_empty, 600);
  EXPECT_EQ(CountNoData(blank), 600);

  // A single data cell spreads to the whole grid when border holes are allowed.
  blank.at(7, 4) = 1.25f;
  stats = FillGaps(blank, options);
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->cells_filled, 599);
  for (float v : blank.values()) EXPECT_NEAR(v, 1.25f, 1e-6);

  // 1 x 1 grid without data.
  frame.width = frame.height = 1;
  HeightGrid one(frame);
  stats = FillGaps(one, options);
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_EQ(stats->holes_filled, 0);
  EXPECT_EQ(stats->cells_left_empty, 1);
}

TEST(GapFillTest, RejectsBadInput) {
  HeightGrid grid = MakeGrid(20, 20, 0.01, kPlane);
  Punch(grid, Rectangle(5, 5, 3, 3));
  const HeightGrid before = grid;
  const auto rejects = [&](const GapFillOptions& options) {
    return FillGaps(grid, options).status().code() == absl::StatusCode::kInvalidArgument;
  };
  GapFillOptions options;
  options.max_hole_area_m2 = -1;
  EXPECT_TRUE(rejects(options));
  options.max_hole_area_m2 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(rejects(options));
  options.max_hole_area_m2 = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(rejects(options));
  options = GapFillOptions{};
  options.tolerance = 0;
  EXPECT_TRUE(rejects(options));
  options.tolerance = 1;
  EXPECT_TRUE(rejects(options));
  options = GapFillOptions{};
  options.max_iterations = 0;
  EXPECT_TRUE(rejects(options));
  options = GapFillOptions{};
  options.smoothing_sweeps = 0;
  EXPECT_TRUE(rejects(options));
  options.smoothing_sweeps = 17;
  EXPECT_TRUE(rejects(options));
  EXPECT_EQ(CountNoData(grid), 9);

  // Bad frames and values.
  GridFrame frame = grid.frame();
  frame.resolution = 0;
  HeightGrid flat(frame);
  EXPECT_EQ(FillGaps(flat, GapFillOptions{}).status().code(), absl::StatusCode::kInvalidArgument);
  frame.resolution = std::numeric_limits<double>::quiet_NaN();
  HeightGrid nan_resolution(frame);
  EXPECT_EQ(FillGaps(nan_resolution, GapFillOptions{}).status().code(),
            absl::StatusCode::kInvalidArgument);
  HeightGrid short_values = grid;
  short_values.values().pop_back();
  EXPECT_EQ(FillGaps(short_values, GapFillOptions{}).status().code(),
            absl::StatusCode::kInvalidArgument);
  HeightGrid infinite = grid;
  infinite.at(15, 15) = std::numeric_limits<float>::infinity();
  EXPECT_EQ(FillGaps(infinite, GapFillOptions{}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(CountNoData(infinite), 9);  // unchanged
}

}  // namespace
}  // namespace scanforge
