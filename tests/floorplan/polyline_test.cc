#include "services/floorplan/polyline.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"

namespace scanforge {
namespace {

double NearestVertex(const Polyline& line, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& v : line.points) best = std::min(best, (v - p).norm());
  return best;
}

// The inside of a square room's outline as (4.3) leaves it: 5 mm vertices along the walls,
// every corner cut by a chamfer from 4.6 cm along one wall to 5.1 cm along the other.
Polyline ChamferedSquare(double side) {
  Polyline line;
  const Eigen::Vector2d corners[4] = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d a = corners[c], b = corners[(c + 1) % 4];
    const Eigen::Vector2d dir = (b - a).normalized();
    for (double s = 0.046; s <= side - 0.051 + 1e-9; s += 0.005) line.points.push_back(a + s * dir);
  }
  return line;
}

TEST(SimplifyPolylineTest, KeepsEveryVertexFartherThanTheTolerance) {
  Polyline zigzag{.points = {{0, 0}, {1, 0.004}, {2, 0}, {3, 0.02}, {4, 0}}, .closed = false};
  const Polyline simple = SimplifyPolyline(zigzag, 0.005);
  // (2, 0) lies 13 mm off the chord from (0, 0) to (3, 0.02); (1, 0.004) only 2.7 mm.
  ASSERT_EQ(simple.points.size(), 4u);
  EXPECT_EQ(simple.points[1], Eigen::Vector2d(2, 0));
  EXPECT_EQ(simple.points[2], Eigen::Vector2d(3, 0.02));
  EXPECT_LE(MaxDeviation(zigzag, simple), 0.005);
}

TEST(SimplifyPolylineTest, ASquareOf400VerticesBecomesFour) {
  Polyline square;
  for (int i = 0; i < 100; ++i) square.points.emplace_back(i * 0.01, 0);
  for (int i = 0; i < 100; ++i) square.points.emplace_back(1, i * 0.01);
  for (int i = 0; i < 100; ++i) square.points.emplace_back(1 - i * 0.01, 1);
  for (int i = 0; i < 100; ++i) square.points.emplace_back(0, 1 - i * 0.01);
  const Polyline simple = SimplifyPolyline(square, 0.001);
  EXPECT_EQ(simple.points.size(), 4u);
  EXPECT_LE(MaxDeviation(square, simple), 1e-9);
}

TEST(SharpenCornersTest, RestoresTheCornersOfAChamferedRoom) {
  const Polyline cut = ChamferedSquare(2.0);
  ASSERT_GT(NearestVertex(cut, {0, 0}), 0.04);
  const Polyline sharp = SharpenCorners(cut, 0.005, 0.1, 0.025, 0.1);
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0),
                                        Eigen::Vector2d(2, 2), Eigen::Vector2d(0, 2)}) {
    EXPECT_LT(NearestVertex(sharp, corner), 1e-6) << corner.transpose();
  }
  // Only the chamfers changed: the walls' vertices are all still there.
  EXPECT_LE(MaxDeviation(cut, sharp), 1e-9);
}

TEST(SharpenCornersTest, LeavesAShallowBendAlone) {
  Polyline bend{.points = {}, .closed = false};
  for (int i = 0; i <= 40; ++i) bend.points.emplace_back(i * 0.005, 0);
  for (int i = 1; i <= 40; ++i) bend.points.emplace_back(0.2 + i * 0.005, i * 0.005 * 0.2);
  const Polyline same = SharpenCorners(bend, 0.001, 0.1, 0.025, 0.1);
  EXPECT_EQ(same.points.size(), bend.points.size());
}

}  // namespace
}  // namespace scanforge
