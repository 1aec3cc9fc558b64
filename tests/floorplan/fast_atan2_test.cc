#include "services/floorplan/fast_atan2.h"

#include <cmath>
#include <random>

#include "gtest/gtest.h"

namespace scanforge {
namespace {

// The range images take a point's bin from FastAtan2 wherever it lies farther than 1e-9 of a bin
// (>= 4 mrad) from the bin's edge: an error far below that keeps every point in libm's bin.
TEST(FastAtan2Test, AgreesWithLibmWithinAFewUlpEverywhere) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-100, 100);
  double worst = 0;
  for (int i = 0; i < 2000000; ++i) {
    double y = coordinate(random), x = coordinate(random);
    if (i % 5 == 1) y *= 1e-7;  // along the axes, where the reductions switch
    if (i % 5 == 2) x *= 1e-7;
    if (i % 5 == 3) y = x * (1 + 1e-9 * coordinate(random));  // the diagonals
    worst = std::max(worst, std::abs(FastAtan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(FastAtan2Test, ZerosAndAxesAsLibm) {
  for (const double y : {0.0, -0.0, 1.0, -1.0}) {
    for (const double x : {0.0, -0.0, 1.0, -1.0}) {
      EXPECT_DOUBLE_EQ(FastAtan2(y, x), std::atan2(y, x)) << y << ", " << x;
    }
  }
}

}  // namespace
}  // namespace scanforge
