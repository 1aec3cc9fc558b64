// Cell-level decisions (convex_cells.h) against every point: a cell called wholly inside holds no
// point beyond a plane, and no point within the slack of the region lies in a cell left out.
#include "services/collision/convex_cells.h"

#include <random>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "services/collision/oriented_box.h"

namespace scanforge {
namespace {

// The region's worst plane at p: <= 0 inside.
double Beyond(const std::vector<HullPlane>& planes, const Eigen::Vector3d& p) {
  double worst = -1e300;
  for (const HullPlane& plane : planes) worst = std::max(worst, plane.normal.dot(p) - plane.offset);
  return worst;
}

// Random points, a quarter of them on the grid's cell boundaries (where rounding decides the
// cell) and a quarter on the region's planes.
std::vector<Eigen::Vector3d> TestPoints(const std::vector<HullPlane>& planes, double cell,
                                        std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 6000; ++i) {
    Eigen::Vector3d p(4 * unit(random) - 2, 4 * unit(random) - 2, 4 * unit(random) - 2);
    if (i % 4 == 1) {
      // Onto a cell boundary of the grid Build will make (its origin is the least point,
      // -2.5 on each axis, added below).
      const int axis = static_cast<int>(random() % 3);
      p[axis] = -2.5 + std::round((p[axis] + 2.5) / cell) * cell;
    } else if (i % 4 == 2) {
      const HullPlane& plane = planes[random() % planes.size()];
      const Eigen::Vector3d on = p - plane.normal * (plane.normal.dot(p) - plane.offset);
      if (on.cwiseAbs().maxCoeff() < 2.4) p = on;  // inside the grid's corners below
    }
    points.push_back(p);
  }
  points.emplace_back(-2.5, -2.5, -2.5);
  points.emplace_back(2.5, 2.5, 2.5);
  return points;
}

TEST(ConvexCellsTest, InsideCellsHoldOnlyInsidePointsAndTouchingOnesAllNear) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  int64_t inside_cells_with_points = 0, skipped_points = 0, put_by_box = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // A random box, turned every way.
    OrientedBox box;
    box.center = Eigen::Vector3d(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
    box.half = Eigen::Vector3d(0.2 + unit(random), 0.2 + unit(random), 0.2 + unit(random));
    box.axes = Eigen::Quaterniond(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5,
                                  unit(random) - 0.5)
                   .normalized()
                   .toRotationMatrix();
    if (trial % 5 == 0) box.axes.setIdentity();  // axis-aligned planes: normal.x = 0 exactly
    const absl::InlinedVector<HullPlane, 6> box_planes = BoxPlanes(box);
    const std::vector<HullPlane> planes(box_planes.begin(), box_planes.end());
    const double cell = 0.03 + 0.3 * unit(random);
    const double slack = trial % 2 == 0 ? 0 : 0.3 * unit(random);
    const CorridorIndex index = CorridorIndex::Build(TestPoints(planes, cell, random), cell);
    const ConvexCells region(index, planes);
    const std::vector<Eigen::Vector3d>& points = index.points();
    std::vector<bool> in_inside_cell(points.size()), in_touching_cell(points.size());
    for (int z = 0; z < index.nz(); ++z) {
      for (int y = 0; y < index.ny(); ++y) {
        const ConvexCells::Cells inside = region.Inside(y, z, 0, index.nx() - 1);
        if (!inside.empty()) {
          const CorridorIndex::Run run = index.RowRun(y, z, inside.first, inside.last);
          inside_cells_with_points += !run.empty();
          for (uint32_t i = run.begin; i < run.end; ++i) in_inside_cell[i] = true;
        }
        const ConvexCells::Near near = region.Touching(y, z, 0, index.nx() - 1, slack);
        if (!near.cells.empty()) {
          const CorridorIndex::Run run = index.RowRun(y, z, near.cells.first, near.cells.last);
          for (uint32_t i = run.begin; i < run.end; ++i) {
            // Near: in a touching cell and within the row's box.
            in_touching_cell[i] = (points[i].array() >= near.lo.array()).all() &&
                                  (points[i].array() <= near.hi.array()).all();
            put_by_box += !in_touching_cell[i];
          }
        }
      }
    }
    for (size_t i = 0; i < points.size(); ++i) {
      const double beyond = Beyond(planes, points[i]);
      if (in_inside_cell[i]) {
        EXPECT_LE(beyond, 1e-12) << "trial " << trial << ": " << points[i].transpose();
      }
      if (beyond <= slack) {
        EXPECT_TRUE(in_touching_cell[i]) << "trial " << trial << ": " << points[i].transpose();
      }
      skipped_points += !in_touching_cell[i];
    }
  }
  // Both shortcuts must have had work to do.
  EXPECT_GT(inside_cells_with_points, 0);
  EXPECT_GT(skipped_points, 0);
  EXPECT_GT(put_by_box, 0);
}

}  // namespace
}  // namespace scanforge
