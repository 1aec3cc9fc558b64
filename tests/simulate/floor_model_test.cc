#include "tools/simulate/floor_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tools/simulate/warehouse.h"

namespace scanforge::simulate {
namespace {

const Eigen::AlignedBox2d kExtent(Eigen::Vector2d(-1, -1), Eigen::Vector2d(61, 41));

TEST(FloorModelTest, FlatFloorIsLevelAtZero) {
  const FloorModel floor(FloorOptions::Flat(), 60, 40, kExtent, 7);
  for (const double x : {-0.5, 0.0, 13.3, 59.9}) {
    for (const double y : {-0.5, 0.0, 21.7, 39.9}) EXPECT_EQ(floor.Height(x, y), 0.0);
  }
}

TEST(FloorModelTest, SectionsAreTiltedWithinTheSlopeRange) {
  const FloorOptions options;
  const FloorModel floor(options, 60, 40, kExtent, 7);
  const FloorModel::Features& f = floor.features();
  ASSERT_GE(f.x_knots.size(), 4u);  // 62 m in sections of ~15 m
  for (size_t i = 1; i < f.x_knots.size(); ++i) {
    const double slope = (f.x_heights[i] - f.x_heights[i - 1]) / (f.x_knots[i] - f.x_knots[i - 1]);
    EXPECT_GE(std::abs(slope), options.min_slope - 1e-12) << "section " << i;
    EXPECT_LE(std::abs(slope), options.max_slope + 1e-12) << "section " << i;
  }
  const double cross = (f.y_heights[1] - f.y_heights[0]) / (f.y_knots[1] - f.y_knots[0]);
  EXPECT_LE(std::abs(cross), options.max_cross_slope + 1e-12);
  // The datum: z = 0 at the south-west corner, up to the cross slope's share there.
  EXPECT_NEAR(floor.HeightX(0), 0, 1e-12);
}

TEST(FloorModelTest, FeaturesHaveTheirSizes) {
  const FloorOptions options;
  const FloorModel floor(options, 60, 40, kExtent, 11);
  const FloorModel::Features& f = floor.features();
  ASSERT_EQ(f.bumps.size(), 30u);
  for (const FloorModel::Bump& bump : f.bumps) {
    EXPECT_GE(std::abs(bump.height), 0.002);
    EXPECT_LE(std::abs(bump.height), 0.006);
  }
  // The ramp rises by ramp_rise on top of the sections' own change over it (joints keep off it).
  const auto sections = [&](double x) {
    const size_t i = std::upper_bound(f.x_knots.begin(), f.x_knots.end(), x) - f.x_knots.begin();
    const double t = (x - f.x_knots[i - 1]) / (f.x_knots[i] - f.x_knots[i - 1]);
    return f.x_heights[i - 1] + t * (f.x_heights[i] - f.x_heights[i - 1]);
  };
  EXPECT_NEAR(floor.HeightX(f.ramp_end) - floor.HeightX(f.ramp_start),
              0.3 + sections(f.ramp_end) - sections(f.ramp_start), 1e-9);
  EXPECT_TRUE(floor.OnRamp((f.ramp_start + f.ramp_end) / 2));
  EXPECT_NEAR((f.ramp_end - f.ramp_start) * 0.06, 0.3, 1e-12);
  // The gutter bottom is gutter_depth below its rims.
  const double rim =
      (floor.HeightX(f.gutter_center - 0.15) + floor.HeightX(f.gutter_center + 0.15)) / 2;
  EXPECT_NEAR(rim - floor.HeightX(f.gutter_center), 0.03, 1e-3);
  // Steps change the height by their offset across 1 mm; cracks are their depth deep.
  ASSERT_EQ(f.steps.size(), 3u);
  for (const FloorModel::Joint& step : f.steps) {
    EXPECT_GE(std::abs(step.offset), 0.002);
    EXPECT_LE(std::abs(step.offset), 0.005);
    const auto across = [&](double s) {
      return step.axis == Axis::kX ? floor.HeightX(s) : floor.HeightY(s);
    };
    EXPECT_NEAR(across(step.at + 0.0011) - across(step.at - 0.0001), step.offset, 1e-4);
  }
  ASSERT_EQ(f.cracks.size(), 4u);
  for (const FloorModel::Joint& crack : f.cracks) {
    const auto across = [&](double s) {
      return crack.axis == Axis::kX ? floor.HeightX(s) : floor.HeightY(s);
    };
    const double rim = (across(crack.at - 0.003) + across(crack.at + 0.003)) / 2;
    EXPECT_NEAR(rim - across(crack.at), 0.003, 1e-4);
  }
}

TEST(FloorModelTest, RowBumpsMatchPointwiseBumps) {
  const FloorModel floor(FloorOptions(), 60, 40, kExtent, 3);
  std::vector<double> row(600, 0.0);
  for (const double y : {3.0, 17.25, 33.3}) {
    std::fill(row.begin(), row.end(), 0.0);
    floor.AddBumpsAlongRow(y, 0.05, 0.1, absl::MakeSpan(row));
    for (size_t j = 0; j < row.size(); ++j) {
      ASSERT_NEAR(row[j], floor.Bumps(0.05 + 0.1 * static_cast<double>(j), y), 1e-12);
    }
  }
}

TEST(FloorModelTest, SameSeedSameFloorOtherSeedOtherFloor) {
  const FloorModel a(FloorOptions(), 60, 40, kExtent, 5);
  const FloorModel b(FloorOptions(), 60, 40, kExtent, 5);
  const FloorModel c(FloorOptions(), 60, 40, kExtent, 6);
  EXPECT_EQ(a.Height(12.34, 5.67), b.Height(12.34, 5.67));
  EXPECT_NE(a.Height(12.34, 5.67), c.Height(12.34, 5.67));
}

TEST(FloorModelTest, FloorMeshFollowsTheHeightFunction) {
  absl::StatusOr<Warehouse> warehouse = GenerateWarehouse(WarehouseOptions(), 1);
  ASSERT_TRUE(warehouse.ok()) << warehouse.status();
  const TriangleMesh& mesh = warehouse->mesh;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(0, 1);
  double worst = 0;
  int floor_triangles = 0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (mesh.labels[t] != Label::kFloor && mesh.labels[t] != Label::kRamp) continue;
    ++floor_triangles;
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
    const Eigen::Vector3d p = a + u * (mesh.vertices[tri[1]].cast<double>() - a) +
                              v * (mesh.vertices[tri[2]].cast<double>() - a);
    worst = std::max(worst, std::abs(p.z() - warehouse->FloorHeight(p.x(), p.y())));
  }
  EXPECT_GT(floor_triangles, 50000);
  // Bumps and the gutter are curved; the mesh lines make everything else exact.
  EXPECT_LT(worst, 0.0005);
}

}  // namespace
}  // namespace scanforge::simulate
