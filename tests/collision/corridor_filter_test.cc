// The corridor's point filter: its shortcuts on the range of f_g decide exactly as
// EnvironmentFilter on FloorSurface::HeightAt (with the fallback where there is no height).
#include "services/collision/corridor_filter.h"

#include <random>

#include "gtest/gtest.h"

namespace scanforge {
namespace {

TEST(CorridorFilterTest, SameAsTheFilterOnEveryPointsHeight) {
  std::mt19937 random(23);
  std::uniform_real_distribution<double> unit(0, 1);
  // A nearly flat floor (2 cm of relief) with holes, so most points are near f_g.
  HeightGrid grid(
      GridFrame{.origin_x = 0, .origin_y = 0, .resolution = 0.1, .width = 50, .height = 40});
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 50; ++col) {
      if (unit(random) < 0.1) continue;  // no height here
      grid.at(col, row) = static_cast<float>(0.02 * unit(random));
    }
  }
  const FloorSurface floor(std::move(grid));
  const CorridorBounds bounds{
      .min = {0.5, 0.5}, .max = {4.5, 3.5}, .max_z = 1.5, .fallback_floor = -0.005};
  const double margin = 0.01;
  PointBlock block;
  for (int i = 0; i < 50000; ++i) {
    block.x.push_back(-0.5 + 6 * unit(random));
    block.y.push_back(-0.5 + 5 * unit(random));
    // Mostly within a few centimetres of the floor, some far above and below.
    block.z.push_back(i % 5 == 0 ? -1 + 3 * unit(random) : -0.02 + 0.08 * unit(random));
  }
  std::vector<Eigen::Vector3d> selected;
  CorridorFilter(floor, bounds, margin).Select(block, [&](const Eigen::Vector3d& p) {
    selected.push_back(p);
  });
  std::vector<Eigen::Vector3d> expected;
  for (size_t i = 0; i < block.size(); ++i) {
    const Eigen::Vector3d p(block.x[i], block.y[i], block.z[i]);
    if (p.x() < bounds.min.x() || p.x() > bounds.max.x() || p.y() < bounds.min.y() ||
        p.y() > bounds.max.y() || p.z() > bounds.max_z) {
      continue;
    }
    const double f = floor.HeightAt(p.x(), p.y()).value_or(bounds.fallback_floor);
    if (EnvironmentFilter(p, f, margin)) expected.push_back(p);
  }
  ASSERT_EQ(selected.size(), expected.size());
  for (size_t i = 0; i < selected.size(); ++i) EXPECT_EQ(selected[i], expected[i]);
  EXPECT_GT(expected.size(), 1000u);
  // The box an index's grid is laid over before the points come holds every one of them.
  Eigen::Vector3d lo, hi;
  CorridorFilter(floor, bounds, margin).Box(&lo, &hi);
  for (const Eigen::Vector3d& p : selected) {
    ASSERT_TRUE((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all())
        << p.transpose();
  }
}

}  // namespace
}  // namespace scanforge
