// The corridor index: every point once, each in the cell its coordinates name (the cell-level
// tests rely on the cell's extent), and box queries that miss none.
#include "services/collision/corridor_index.h"

#include <algorithm>
#include <random>

#include "gtest/gtest.h"
#include "services/collision/convex_cells.h"

namespace scanforge {
namespace {

bool Less(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

TEST(CorridorIndexTest, EveryPointOnceInItsCell) {
  std::mt19937 random(29);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Eigen::Vector3d> points;
    const double cell = 0.05 + 0.2 * unit(random);
    for (int i = 0; i < 40000; ++i) {
      points.emplace_back(10 + 8 * unit(random), -3 + 5 * unit(random), 2 * unit(random));
    }
    // A few thousand cells (one bucket) up to a few hundred thousand (many), and a cap that
    // coarsens the cells.
    const int64_t max_cells = trial == 5 ? 5000 : int64_t{1} << 24;
    const CorridorIndex index = CorridorIndex::Build(points, cell, max_cells);
    ASSERT_EQ(index.size(), points.size());
    EXPECT_LE(index.cells(), max_cells);
    const double guard = ConvexCells::kCellGuard;
    for (int z = 0; z < index.nz(); ++z) {
      for (int y = 0; y < index.ny(); ++y) {
        for (int x = 0; x < index.nx(); ++x) {
          const CorridorIndex::Run run = index.RowRun(y, z, x, x);
          const Eigen::Vector3d lo =
              index.origin() + index.cell() * Eigen::Vector3d(x, y, z).array().matrix();
          for (uint32_t i = run.begin; i < run.end; ++i) {
            const Eigen::Vector3d& p = index.points()[i];
            ASSERT_TRUE(((p - lo).array() >= -guard).all() &&
                        ((p - lo).array() <= index.cell() + guard).all())
                << p.transpose() << " not in cell " << x << " " << y << " " << z;
          }
        }
      }
    }
    std::vector<Eigen::Vector3d> sorted = index.points();
    std::sort(sorted.begin(), sorted.end(), Less);
    std::sort(points.begin(), points.end(), Less);
    EXPECT_EQ(sorted, points);
  }
}

// Built from parts on two threads: the same index as from the parts' points in one vector.
TEST(CorridorIndexTest, PartsOnThreadsGiveTheSameIndex) {
  std::mt19937 random(31);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::vector<Eigen::Vector3d>> parts(7);
  std::vector<Eigen::Vector3d> all;
  for (size_t p = 0; p < parts.size(); ++p) {
    const int n = p == 3 ? 0 : 2000 + static_cast<int>(random() % 20000);  // one part empty
    for (int i = 0; i < n; ++i) {
      parts[p].emplace_back(-4 + 9 * unit(random), 3 * unit(random), 2.5 * unit(random));
      all.push_back(parts[p].back());
    }
  }
  const CorridorIndex one = CorridorIndex::Build(all, 0.07);
  const CorridorIndex split = CorridorIndex::Build(std::move(parts), 0.07, 2);
  ASSERT_EQ(split.cells(), one.cells());
  EXPECT_EQ(split.origin(), one.origin());
  EXPECT_EQ(split.points(), one.points());
  for (int z = 0; z < one.nz(); ++z) {
    for (int y = 0; y < one.ny(); ++y) {
      for (int x = 0; x < one.nx(); ++x) {
        ASSERT_EQ(split.RowRun(y, z, x, x).begin, one.RowRun(y, z, x, x).begin);
        ASSERT_EQ(split.RowRun(y, z, x, x).end, one.RowRun(y, z, x, x).end);
      }
    }
  }
}

}  // namespace
}  // namespace scanforge
