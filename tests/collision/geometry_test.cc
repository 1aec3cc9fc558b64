// The vehicle's geometry: hulls, boxes, the OBB tree and its balance, safety zones, vehicle.json.
#include <random>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/collision/exchange_json.h"
#include "services/collision/obb_tree.h"
#include "services/collision/vehicle.h"
#include "tests/collision/collision_testing.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

TEST(ConvexHullTest, HoldsItsPointsAndEachFaceIsSpannedByThem) {
  std::mt19937 random(1);
  std::normal_distribution<double> gauss;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 300; ++i) points.emplace_back(gauss(random), gauss(random), gauss(random));
  absl::StatusOr<ConvexHull> hull = BuildConvexHull(points);
  ASSERT_TRUE(hull.ok()) << hull.status();
  for (const Eigen::Vector3d& p : points) EXPECT_TRUE(hull->Contains(p));
  // Every face plane passes through three input points and has all of them on its inner side:
  // so the hull is no larger than the points' hull and holds it.
  for (size_t f = 0; f < hull->planes.size(); ++f) {
    const HullPlane& plane = hull->planes[f];
    EXPECT_NEAR(plane.normal.norm(), 1, 1e-12);
    for (int v : hull->triangles[f]) {
      EXPECT_NEAR(plane.normal.dot(hull->vertices[v]), plane.offset, 1e-9);
    }
  }
}

TEST(ConvexHullTest, DistanceOfABox) {
  absl::StatusOr<ConvexHull> hull =
      BuildConvexHull(testing::BoxPart("b", {0, 0, 0}, {1, 1, 1}).vertices);
  ASSERT_TRUE(hull.ok());
  EXPECT_NEAR(hull->volume, 1, 1e-12);
  EXPECT_DOUBLE_EQ(hull->Distance({0.5, 0.5, 0.5}), 0);
  EXPECT_NEAR(hull->Distance({0.5, 0.5, 1.3}), 0.3, 1e-12);         // over a face
  EXPECT_NEAR(hull->Distance({2, 2, 0.5}), std::sqrt(2.0), 1e-12);  // off an edge
  EXPECT_NEAR(hull->Distance({2, 2, 2}), std::sqrt(3.0), 1e-12);    // off a vertex
  EXPECT_TRUE(hull->Contains({1, 1, 1}));
  EXPECT_TRUE(hull->Contains({1 + 0.5e-6, 0.5, 0.5}));
  EXPECT_FALSE(hull->Contains({1 + 1e-5, 0.5, 0.5}));
}

TEST(VehicleTest, DegeneratePartIsNamed) {
  PartSpec flat{.name = "plate", .vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}};
  absl::StatusOr<Vehicle> vehicle =
      BuildVehicle("agv", {testing::BoxPart("chassis", {0, 0, 0}, {1, 1, 1}), flat}, {});
  ASSERT_FALSE(vehicle.ok());
  EXPECT_EQ(vehicle.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(vehicle.status().message(), HasSubstr("part 'plate'"));
  EXPECT_THAT(vehicle.status().message(), HasSubstr("no volume"));
}

TEST(OrientedBoxTest, HoldsTheHullAndFitsATiltedBox) {
  // A 2 x 0.4 x 0.2 box turned 30 degrees about z: the fit finds its own axes.
  const double c = std::cos(0.5236), s = std::sin(0.5236);
  std::vector<Eigen::Vector3d> corners;
  for (const Eigen::Vector3d& v : testing::BoxPart("b", {-1, -0.2, -0.1}, {1, 0.2, 0.1}).vertices) {
    corners.emplace_back(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
  }
  const OrientedBox box = FitOrientedBox(corners);
  EXPECT_NEAR(box.Volume(), 2 * 0.4 * 0.2, 1e-9);
  for (const Eigen::Vector3d& v : corners) EXPECT_TRUE(box.Contains(v));
}

TEST(ObbTreeTest, InnerBoxesHoldTheirLeavesAndDepthIsChecked) {
  // Boxes at 1, 2, 4, 8, ... m: merging closest centres makes a chain, which the balance check
  // replaces by a median-split tree.
  std::vector<OrientedBox> boxes;
  for (int i = 0; i < 16; ++i) {
    OrientedBox b;
    b.center = Eigen::Vector3d(std::pow(2.0, i), 0, 0);
    b.half = Eigen::Vector3d(0.1, 0.1, 0.1);
    boxes.push_back(b);
  }
  const ObbTree chain = BuildObbTree(boxes);
  EXPECT_TRUE(chain.rebuilt_balanced);
  EXPECT_EQ(chain.depth, 5);
  // Evenly spaced boxes: the closest-centres tree is balanced already.
  for (int i = 0; i < 16; ++i) boxes[i].center = Eigen::Vector3d(i, (i % 4) * 0.3, 0);
  const ObbTree even = BuildObbTree(boxes);
  EXPECT_FALSE(even.rebuilt_balanced);
  EXPECT_LE(even.depth, 2 * 4 + 1);
  for (const ObbTree* tree : {&chain, &even}) {
    for (const ObbTree::Node& node : tree->nodes) {
      if (node.part >= 0) continue;
      for (const ObbTree::Node* child : {&tree->nodes[node.left], &tree->nodes[node.right]}) {
        for (const Eigen::Vector3d& corner : child->box.Corners()) {
          EXPECT_TRUE(node.box.Contains(corner));
        }
      }
    }
  }
}

TEST(SafetyZoneTest, StarShapedPolygonAndItsBoundary) {
  // An L is star-shaped (its corner region sees everything).
  absl::StatusOr<SafetyZone> zone =
      SafetyZone::Create("l", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0.1, 0.15);
  ASSERT_TRUE(zone.ok()) << zone.status();
  EXPECT_TRUE(zone->Contains({0.5, 0.5, 0.12}));
  EXPECT_TRUE(zone->Contains({2, 0.5, 0.1}));      // on an edge, at z_min
  EXPECT_TRUE(zone->Contains({1, 1, 0.15}));       // the reflex vertex, at z_max
  EXPECT_TRUE(zone->Contains({0, 2, 0.12}));       // a vertex
  EXPECT_FALSE(zone->Contains({1.5, 1.5, 0.12}));  // the L's notch
  EXPECT_FALSE(zone->Contains({0.5, 0.5, 0.2}));
  // Clockwise input is turned round.
  EXPECT_TRUE(SafetyZone::Create("cw", {{0, 0}, {0, 1}, {1, 1}, {1, 0}}, 0, 0.1).ok());
}

TEST(SafetyZoneTest, NotStarShapedIsNamed) {
  // A comb: no point sees into both teeth.
  absl::StatusOr<SafetyZone> comb = SafetyZone::Create(
      "comb", {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, 0.1, 0.15);
  ASSERT_FALSE(comb.ok());
  EXPECT_THAT(comb.status().message(), HasSubstr("safety zone 'comb'"));
  EXPECT_THAT(comb.status().message(), HasSubstr("not star-shaped"));
  // A pentagram drawn as one self-crossing loop: its edges all face the centre, but it winds
  // round it twice.
  std::vector<Eigen::Vector2d> star;
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * 3.14159265358979 * (2 * i) / 5;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  EXPECT_THAT(SafetyZone::Create("pentagram", star, 0, 0.1).status().message(),
              HasSubstr("not star-shaped"));
  absl::StatusOr<Vehicle> vehicle =
      BuildVehicle("agv", {testing::BoxPart("c", {0, 0, 0}, {1, 1, 1})},
                   {{.name = "comb",
                     .polygon = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}},
                     .z_min = 0.1,
                     .z_max = 0.15}});
  EXPECT_THAT(vehicle.status().message(), HasSubstr("vehicle 'agv': safety zone 'comb'"));
}

TEST(VehicleJsonTest, ReadsTheExchangeFormat) {
  absl::StatusOr<VehicleDocument> doc = ParseVehicleJson(R"({"name": "fork-agv",
    "parts": [{"name": "chassis", "vertices": [[0.0, -0.75, 0.08], [2.0, -0.75, 0.08],
              [2.0, 0.75, 0.08], [0.0, 0.75, 0.08], [0.0, -0.75, 2.0], [2.0, 0.75, 2.0]]}],
    "safety_zones": [{"name": "normal", "polygon": [[-0.5, -1], [3, -1], [3, 1], [-0.5, 1]],
                      "z_min": 0.10, "z_max": 0.15}]})");
  ASSERT_TRUE(doc.ok()) << doc.status();
  EXPECT_EQ(doc->name, "fork-agv");
  ASSERT_EQ(doc->parts.size(), 1u);
  EXPECT_EQ(doc->parts[0].vertices[1], Eigen::Vector3d(2.0, -0.75, 0.08));
  ASSERT_EQ(doc->zones.size(), 1u);
  EXPECT_DOUBLE_EQ(doc->zones[0].z_max, 0.15);
}

TEST(VehicleJsonTest, ErrorsNameTheJsonPath) {
  const auto error = [](const std::string& json) {
    return std::string(ParseVehicleJson(json).status().message());
  };
  EXPECT_EQ(error(R"({"name": "a", "parts": [{"name": "p", "vertices": [[0,0,0], [1,0]]}]})"),
            "vehicle.json: parts[0].vertices[1]: expected 3 numbers");
  EXPECT_EQ(error(R"({"name": "a", "parts": [{"vertices": []}]})"),
            "vehicle.json: parts[0]: missing \"name\"");
  EXPECT_EQ(error(R"({"name": 3, "parts": []})"), "vehicle.json: name: expected a string");
  EXPECT_EQ(error(R"({"name": "a"})"),
            "vehicle.json: (top level): give either \"parts\" or \"mesh\"");
  EXPECT_EQ(error(R"({"name": "a", "mesh": "m.obj", "safety_zones": [{"name": "z",
    "polygon": [[0, 0], [1, 0], [1, 1]], "z_min": "low", "z_max": 1}]})"),
            "vehicle.json: safety_zones[0].z_min: expected a number");
  EXPECT_THAT(error("{not json"), HasSubstr("vehicle.json: not valid JSON"));
}

TEST(PathJsonTest, ReadsTheExchangeFormatAndNamesErrors) {
  absl::StatusOr<PathDocument> path = ParsePathJson(R"({"step": 0.05, "segments": [
    {"type": "line", "from": [0, 0], "to": [1, 0], "safety_zone": "normal", "direction": "forward"},
    {"type": "curve", "points": [[1, 0], [1.5, 0.2], [2, 1]], "safety_zone": "slow",
     "direction": "backward"}]})");
  ASSERT_TRUE(path.ok()) << path.status();
  EXPECT_DOUBLE_EQ(path->step, 0.05);
  ASSERT_EQ(path->segments.size(), 2u);
  EXPECT_EQ(path->segments[1].type, PathSegmentSpec::Type::kCurve);
  EXPECT_EQ(path->segments[1].direction, TravelDirection::kBackward);
  EXPECT_EQ(path->segments[1].safety_zone, "slow");
  EXPECT_EQ(ParsePathJson(R"({"segments": [{"type": "line", "from": [0, 0], "to": [1]}]})")
                .status()
                .message(),
            "path.json: segments[0].to: expected 2 numbers");
  EXPECT_EQ(ParsePathJson(R"({"segments": [{"type": "arc"}]})").status().message(),
            "path.json: segments[0].type: expected \"line\" or \"curve\", got \"arc\"");
  EXPECT_EQ(ParsePathJson(R"({"segments": [{"type": "line", "from": [0, 0], "to": [1, 0],
            "direction": "sideways"}]})")
                .status()
                .message(),
            "path.json: segments[0].direction: expected \"forward\" or \"backward\", got "
            "\"sideways\"");
}

}  // namespace
}  // namespace scanforge
