// Poses on the floor (slopes, ramps, backward segments, curves), the floor margin, and
// collisions.json.
#include "common/util/json_value.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/collision/collisions_json.h"
#include "services/collision/corridor_sources.h"
#include "services/collision/path_check.h"
#include "tests/collision/collision_testing.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

PathSegmentSpec Line(Eigen::Vector2d from, Eigen::Vector2d to,
                     TravelDirection direction = TravelDirection::kForward) {
  return {.points = {from, to}, .direction = direction};
}

TEST(PathPosesTest, LineSamplesEveryStepAndItsEnd) {
  const std::vector<Eigen::Vector2d> samples = SegmentSamples(Line({0, 0}, {1.02, 0}), 0.25);
  ASSERT_EQ(samples.size(), 6u);
  EXPECT_NEAR(samples[4].x(), 1.0, 1e-12);
  EXPECT_EQ(samples[5], Eigen::Vector2d(1.02, 0));
  EXPECT_EQ(SegmentSamples(Line({0, 0}, {1, 0}), 0.25).size(), 5u);
}

TEST(PathPosesTest, SlopeGivesUpAsThePlaneNormalAndZOnTheFloor) {
  const double a = 0.08, b = -0.05;
  const FloorSurface floor = testing::PlaneFloor(a, b, 2.0);
  const PathDocument path{.step = 0.5, .segments = {Line({-3, 1}, {4, 3})}};
  absl::StatusOr<std::vector<VehiclePose>> poses = PathPoses(path, floor, {});
  ASSERT_TRUE(poses.ok()) << poses.status();
  const Eigen::Vector3d normal = Eigen::Vector3d(-a, -b, 1).normalized();
  for (const VehiclePose& pose : *poses) {
    EXPECT_NEAR((pose.rotation.col(2) - normal).norm(), 0, 1e-5);
    EXPECT_NEAR(pose.position.z(), a * pose.position.x() + b * pose.position.y() + 2.0, 1e-5);
    EXPECT_NEAR((pose.rotation.transpose() * pose.rotation - Eigen::Matrix3d::Identity()).norm(), 0,
                1e-12);
    EXPECT_NEAR(pose.rotation.determinant(), 1, 1e-12);
    // +x along the travel, in the floor's plane.
    const Eigen::Vector2d travel = Eigen::Vector2d(7, 2).normalized();
    EXPECT_GT(pose.rotation.col(0).head<2>().normalized().dot(travel), 1 - 1e-6);
    EXPECT_NEAR(pose.rotation.col(0).dot(pose.rotation.col(2)), 0, 1e-12);
  }
}

TEST(PathPosesTest, RampNormalsFollowTheTilt) {
  // Flat, then a 10 % ramp rising along +x from x = 0: up tilts back against the climb.
  HeightGrid grid(
      GridFrame{.origin_x = -10, .origin_y = -5, .resolution = 0.05, .width = 400, .height = 200});
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      grid.at(col, row) = static_cast<float>(std::max(0.0, 0.1 * grid.frame().CenterX(col)));
    }
  }
  const FloorSurface floor(std::move(grid));
  const PathDocument path{.step = 0.5, .segments = {Line({-6, 0}, {6, 0})}};
  absl::StatusOr<std::vector<VehiclePose>> poses = PathPoses(path, floor, {});
  ASSERT_TRUE(poses.ok());
  for (const VehiclePose& pose : *poses) {
    const double x = pose.position.x();
    if (x < -1) {
      EXPECT_NEAR(pose.rotation.col(2).x(), 0, 1e-6) << x;
    } else if (x > 1) {
      EXPECT_NEAR(pose.rotation.col(2).x(), -0.1 / std::sqrt(1.01), 1e-5) << x;
    }
  }
}

TEST(PathPosesTest, BackwardCurveAndTheLastSampleKeepsItsHeading) {
  const FloorSurface floor = testing::PlaneFloor(0, 0, 0);
  PathDocument path;
  path.segments.push_back({.type = PathSegmentSpec::Type::kCurve,
                           .points = {{0, 0}, {1, 0}, {2, 1}, {2, 2}},
                           .direction = TravelDirection::kBackward});
  absl::StatusOr<std::vector<VehiclePose>> poses = PathPoses(path, floor, {});
  ASSERT_TRUE(poses.ok());
  ASSERT_EQ(poses->size(), 4u);
  // Backward: +x points against the travel.
  EXPECT_NEAR(((*poses)[0].rotation.col(0) - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(((*poses)[1].rotation.col(0) - Eigen::Vector3d(-1, -1, 0).normalized()).norm(), 0,
              1e-12);
  EXPECT_NEAR(((*poses)[2].rotation.col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(((*poses)[3].rotation.col(0) - (*poses)[2].rotation.col(0)).norm(), 0, 1e-12);
  EXPECT_NEAR((*poses)[3].s, 1 + std::sqrt(2.0) + 1, 1e-12);
}

TEST(PathPosesTest, LeavingTheSurveyedFloorNamesTheSegment) {
  const FloorSurface floor = testing::PlaneFloor(0, 0, 0, 5);
  const PathDocument path{.step = 0.5, .segments = {Line({0, 0}, {1, 0}), Line({1, 0}, {8, 0})}};
  absl::StatusOr<std::vector<VehiclePose>> poses = PathPoses(path, floor, {});
  ASSERT_FALSE(poses.ok());
  EXPECT_THAT(poses.status().message(), HasSubstr("path segment 1: sample"));
  EXPECT_THAT(poses.status().message(), HasSubstr("off the surveyed floor"));
}

Vehicle BoxVehicle() {
  absl::StatusOr<Vehicle> vehicle =
      BuildVehicle("box", {testing::BoxPart("body", {-0.5, -0.5, 0.005}, {0.5, 0.5, 1.0})},
                   {{.name = "normal",
                     .polygon = {{-1, -1}, {2, -1}, {2, 1}, {-1, 1}},
                     .z_min = 0.1,
                     .z_max = 0.15}});
  EXPECT_TRUE(vehicle.ok()) << vehicle.status();
  return *std::move(vehicle);
}

TEST(FloorMarginTest, PointsJustAboveTheFloorAreNotObstacles) {
  const FloorSurface floor = testing::PlaneFloor(0.1, 0, 0);
  const Vehicle vehicle = BoxVehicle();  // its body starts 5 mm above the floor
  const PathDocument path{.step = 0.5, .segments = {Line({0, 0}, {1, 0})}};
  for (const auto& [height, collides] : {std::pair{0.008, false}, std::pair{0.012, true}}) {
    PointBlock block;
    block.x = {0.2};
    block.y = {0};
    block.z = {0.1 * 0.2 + height};
    PointCloudCorridors source(&block, &floor, {.floor_margin = 0.01});
    absl::StatusOr<PathCheck> check = CheckPath(vehicle, path, floor, source, {});
    ASSERT_TRUE(check.ok()) << check.status();
    EXPECT_EQ(check->summary.poses_in_collision > 0, collides) << height;
  }
}

TEST(CollisionsJsonTest, ExactKeysAndNulls) {
  const FloorSurface floor = testing::PlaneFloor(0, 0, 0);
  const Vehicle vehicle = BoxVehicle();
  PathDocument path{.step = 1, .segments = {Line({0, 0}, {4, 0})}};
  path.segments[0].safety_zone = "normal";
  PointBlock block;
  block.x = {4.5, 3.0};  // in the zone ahead of pose 2; in the body at pose 3
  block.y = {0, 0};
  block.z = {0.12, 0.5};
  PointCloudCorridors source(&block, &floor, {});
  absl::StatusOr<PathCheck> check = CheckPath(vehicle, path, floor, source, {});
  ASSERT_TRUE(check.ok()) << check.status();
  const std::string json = CollisionsJson(vehicle, *check);
  absl::StatusOr<google::protobuf::Value> value = JsonValueRef::Parse(json, "collisions.json");
  ASSERT_TRUE(value.ok()) << value.status();
  const auto& root = value->struct_value().fields();
  EXPECT_EQ(root.size(), 3u);
  const auto& poses = root.at("poses").list_value().values();
  ASSERT_EQ(poses.size(), 5);
  std::vector<std::string> keys;
  for (const auto& [key, v] : poses[0].struct_value().fields()) keys.push_back(key);
  EXPECT_THAT(keys, ::testing::UnorderedElementsAre("index", "segment", "s", "position", "rotation",
                                                    "clearance"));
  EXPECT_EQ(poses[0].struct_value().fields().at("clearance").kind_case(),
            google::protobuf::Value::kNullValue);
  const auto& rotation = poses[3].struct_value().fields().at("rotation").list_value().values();
  ASSERT_EQ(rotation.size(), 3);
  EXPECT_EQ(rotation[0].list_value().values(0).number_value(), 1);
  EXPECT_EQ(poses[3].struct_value().fields().at("clearance").number_value(), 0);
  const auto& events = root.at("events").list_value().values();
  std::vector<std::string> kinds;
  for (const auto& e : events) {
    const auto& f = e.struct_value().fields();
    kinds.push_back(f.at("kind").string_value());
    EXPECT_EQ(f.at("point").list_value().values_size(), 3);
    if (f.at("kind").string_value() == "safety_zone") {
      EXPECT_EQ(f.at("zone").string_value(), "normal");
      EXPECT_FALSE(f.contains("part"));
    } else {
      EXPECT_EQ(f.at("part").string_value(), "body");
    }
  }
  EXPECT_THAT(kinds, ::testing::Contains("safety_zone"));
  EXPECT_THAT(kinds, ::testing::Contains("part"));
  const auto& summary = root.at("summary").struct_value().fields();
  EXPECT_EQ(summary.at("poses").number_value(), 5);
  EXPECT_EQ(summary.at("poses_in_collision").number_value(), check->summary.poses_in_collision);
  EXPECT_EQ(summary.at("first_collision_s").number_value(), *check->summary.first_collision_s);
  EXPECT_THAT(json, HasSubstr("\"first_collision_s\":"));
}

TEST(PathCheckTest, UnknownZoneNamesTheSegment) {
  const FloorSurface floor = testing::PlaneFloor(0, 0, 0);
  PathDocument path{.step = 1, .segments = {Line({0, 0}, {1, 0}), Line({1, 0}, {2, 0})}};
  path.segments[1].safety_zone = "slow";
  PointBlock block;
  PointCloudCorridors source(&block, &floor, {});
  EXPECT_EQ(CheckPath(BoxVehicle(), path, floor, source, {}).status().message(),
            "path segment 1: vehicle 'box' has no safety zone 'slow'");
}

}  // namespace
}  // namespace scanforge
