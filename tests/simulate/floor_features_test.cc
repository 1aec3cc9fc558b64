// The dock pit and a steep forklift ramp: FloorHeight, the floor mesh and the scanned labels
// agree on them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/simulate/collecting_sink.h"
#include "tools/simulate/floor_mesh.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {
namespace {

constexpr double kLength = 20, kWidth = 12;

// A level room with a 0.5 m deep pit at x 8-11, y 3-6 (sloped sides of 0.3 m) and a 15 % ramp
// rising 0.3 m from x = 14.
WarehouseOptions Room() {
  WarehouseOptions options = WarehouseOptions::EmptyRoom(kLength, kWidth, 4);
  FloorOptions& floor = options.floor;
  floor.pit_depth = 0.5;
  floor.pit_x0 = 8 / kLength;
  floor.pit_x1 = 11 / kLength;
  floor.pit_y0 = 3 / kWidth;
  floor.pit_y1 = 6 / kWidth;
  floor.pit_side_run = 0.3;
  floor.ramp_rise = 0.3;
  floor.ramp_slope = 0.15;
  floor.ramp_start = 14 / kLength;
  return options;
}

TEST(FloorFeaturesTest, FloorHeightHasThePitAndTheRamp) {
  absl::StatusOr<Warehouse> room = GenerateWarehouse(Room(), 1);
  ASSERT_TRUE(room.ok()) << room.status();
  EXPECT_NEAR(room->FloorHeight(9.5, 4.5), -0.5, 1e-12);    // the pit's bottom
  EXPECT_NEAR(room->FloorHeight(8.15, 4.5), -0.25, 1e-12);  // half way down its west side
  EXPECT_NEAR(room->FloorHeight(7.9, 4.5), 0, 1e-12);       // outside it
  EXPECT_NEAR(room->FloorHeight(9.5, 6.1), 0, 1e-12);
  EXPECT_TRUE(room->floor.OnPitSide(8.15, 4.5));
  EXPECT_FALSE(room->floor.OnPitSide(9.5, 4.5));
  // The ramp: 15 % over 2 m.
  EXPECT_NEAR(room->FloorHeight(15, 2) - room->FloorHeight(14.5, 2), 0.075, 1e-12);
  EXPECT_NEAR(room->FloorHeight(17, 2), 0.3, 1e-12);
}

TEST(FloorFeaturesTest, FloorMeshIsExactOverPitAndRamp) {
  absl::StatusOr<Warehouse> room = GenerateWarehouse(Room(), 1);
  ASSERT_TRUE(room.ok()) << room.status();
  const TriangleMesh& mesh = room->mesh;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  double worst = 0;
  int pit_sides = 0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (mesh.labels[t] != Label::kFloor && mesh.labels[t] != Label::kRamp) continue;
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[tri[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[tri[2]].cast<double>();
    const Eigen::Vector3d centre = (a + b + c) / 3;
    if (mesh.labels[t] == Label::kRamp && centre.x() < 12) ++pit_sides;
    for (int k = 0; k < 4; ++k) {
      double u = unit(rng), v = unit(rng);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const Eigen::Vector3d p = a + u * (b - a) + v * (c - a);
      worst = std::max(worst, std::abs(p.z() - room->FloorHeight(p.x(), p.y())));
    }
  }
  EXPECT_GT(pit_sides, 0);
  // Planar pieces only, the pit's corners folded along their diagonals: float rounding is all.
  EXPECT_LT(worst, 1e-5);
}

TEST(FloorFeaturesTest, ScannedPitAndRampAreFloorOnFloorHeight) {
  SurveyOptions options;
  options.scene = Room();
  options.scanner.step_mrad = 8;
  options.stations.positions = {{12, 4.5}};
  CollectingSink sink;
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(options, sink);
  ASSERT_TRUE(survey.ok()) << survey.status();
  const CollectingSink::Scan& scan = sink.scans[0];
  int pit_bottom = 0, ramp = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const auto label = static_cast<Label>(scan.labels[i]);
    if (label != Label::kFloor && label != Label::kRamp) continue;
    const Eigen::Vector3d local(scan.points.x[i], scan.points.y[i], scan.points.z[i]);
    const Eigen::Vector3d world = scan.info.pose.Apply(local);
    const double floor = survey->warehouse.FloorHeight(world.x(), world.y());
    const double sigma =
        options.scanner.range_noise + options.scanner.range_noise_per_m * local.norm();
    // Noise along the beam moves a point across the slope too: on the pit's sides (gradient
    // 0.5 / 0.3) the height error grows by up to the gradient.
    ASSERT_NEAR(world.z(), floor, 5 * sigma * (1 + 0.5 / 0.3)) << "point " << i;
    // The pit's bottom, 2 cm in from its sides (noise moves points across the edge).
    if (world.x() > 8.32 && world.x() < 10.68 && world.y() > 3.32 && world.y() < 5.68) {
      ASSERT_NEAR(floor, -0.5, 1e-9);
      ASSERT_EQ(label, Label::kFloor) << "point " << i;  // the pit's bottom is floor
      ++pit_bottom;
    }
    if (world.x() > 14.01 && world.x() < 15.99) {
      ASSERT_EQ(label, Label::kRamp) << "point " << i;
      ++ramp;
    }
  }
  EXPECT_GT(pit_bottom, 100);
  EXPECT_GT(ramp, 100);
}

}  // namespace
}  // namespace scanforge::simulate
