// The corridor index: every point once, each in the cell its coordinates name (the cell-level
// tests rely on the cell's extent), and box queries that miss none.
#include "services/collision/corridor_index.h"

#include <algorithm>
#include <random>

#include "common/util/parallel_for.h"
#include "gtest/gtest.h"
#include "services/collision/convex_cells.h"

namespace scanforge {
namespace {

bool Less(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

// Every point of `points` once in `index`, each in the cell its coordinates name.
void ExpectEveryPointOnceInItsCell(const CorridorIndex& index,
                                   std::vector<Eigen::Vector3d> points) {
  ASSERT_EQ(index.size(), points.size());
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
    EXPECT_LE(index.cells(), max_cells);
    ExpectEveryPointOnceInItsCell(index, points);
  }
}

// The rows a box's walk visits: exactly those of its cells with a point in its x range, in order,
// whichever blocks of rows it skips.
TEST(CorridorIndexTest, OccupiedRowsAreEveryRowWithAPoint) {
  std::mt19937 random(41);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Eigen::Vector3d> points;
  // Clustered, so that many blocks of rows are empty and some rows in occupied blocks are too.
  for (int cluster = 0; cluster < 12; ++cluster) {
    const Eigen::Vector3d at(6 * unit(random), 4 * unit(random), 2 * unit(random));
    for (int i = 0; i < 300; ++i) {
      points.push_back(at + 0.15 * Eigen::Vector3d(unit(random), unit(random), unit(random)));
    }
  }
  const CorridorIndex index = CorridorIndex::Build(points, 0.05);
  for (int trial = 0; trial < 200; ++trial) {
    CorridorIndex::CellBox cells;
    for (int axis = 0; axis < 3; ++axis) {
      const int n = axis == 0 ? index.nx() : axis == 1 ? index.ny() : index.nz();
      const int a = static_cast<int>(random() % n), b = static_cast<int>(random() % n);
      cells.lo[axis] = std::min(a, b);
      cells.hi[axis] = std::max(a, b);
    }
    std::vector<std::pair<int, int>> expected, visited;
    for (int z = cells.lo.z(); z <= cells.hi.z(); ++z) {
      for (int y = cells.lo.y(); y <= cells.hi.y(); ++y) {
        if (!index.RowRun(y, z, cells.lo.x(), cells.hi.x()).empty()) expected.emplace_back(y, z);
      }
    }
    index.ForEachOccupiedRow(cells, [&](int y, int z) {
      visited.emplace_back(y, z);
      return true;
    });
    ASSERT_EQ(visited, expected) << "trial " << trial;
  }
}

// As a corridor's index: the grid laid over a box wider than the points, before they come.
TEST(CorridorIndexTest, AGridWiderThanThePoints) {
  std::mt19937 random(37);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 30000; ++i) {
    points.emplace_back(2 + 3 * unit(random), 1 + 2 * unit(random), 0.5 + unit(random));
  }
  CorridorIndex::Builder builder({0, 0, 0.25}, {6, 4, 2}, 0.06, 1);
  for (const Eigen::Vector3d& p : points) builder.Add(0, p);
  const CorridorIndex index = builder.Finish(1);
  EXPECT_EQ(index.origin(), Eigen::Vector3d(0, 0, 0.25));
  ExpectEveryPointOnceInItsCell(index, points);
}

// Filled from parts on two threads: the same index as from the parts' points in one vector.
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
  // On the grid Build lays over the points' bounds.
  Eigen::Vector3d lo = all[0], hi = all[0];
  for (const Eigen::Vector3d& p : all) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  CorridorIndex::Builder builder(lo, hi, 0.07, parts.size());
  ASSERT_TRUE(ParallelFor(parts.size(), 2, [&](size_t p) {
                for (const Eigen::Vector3d& q : parts[p]) builder.Add(p, q);
                return absl::OkStatus();
              }).ok());
  const CorridorIndex split = builder.Finish(2);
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
