// No false negatives: the indexed check (corridor, voxel rows, OBB tree, hulls) against every
// environment point tested against every part and zone at every pose.
#include <random>

#include "gtest/gtest.h"
#include "services/collision/corridor_sources.h"
#include "services/collision/path_check.h"
#include "services/collision/pose_checker.h"
#include "tests/collision/collision_testing.h"

namespace scanforge {
namespace {

using Kind = CollisionEvent::Kind;

// What the brute force expects at one pose: the zone, then per part kPart or kPartObb.
struct Expected {
  bool zone = false;
  std::vector<int> kind;  // per part: -1 none, else Kind
  double clearance = 1.0;
};

Expected BruteForce(const Vehicle& vehicle, const SafetyZone* zone, const VehiclePose& pose,
                    const std::vector<Eigen::Vector3d>& points, double cap) {
  Expected e;
  e.kind.assign(vehicle.parts.size(), -1);
  e.clearance = cap;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d local = pose.rotation.transpose() * (p - pose.position);
    if (zone != nullptr && zone->Contains(local)) e.zone = true;
    for (size_t k = 0; k < vehicle.parts.size(); ++k) {
      const VehiclePart& part = vehicle.parts[k];
      if (part.Contains(local)) {
        e.kind[k] = static_cast<int>(Kind::kPart);
      } else if (part.box.Contains(local) && e.kind[k] < 0) {
        e.kind[k] = static_cast<int>(Kind::kPartObb);
      }
      e.clearance = std::min(e.clearance, part.hull.Distance(local));
    }
  }
  return e;
}

void ExpectSame(const Vehicle& vehicle, const SafetyZone* zone, const VehiclePose& pose,
                const PoseResult& got, const Expected& want, double cap) {
  size_t next = 0;
  if (want.zone) {
    ASSERT_LT(next, got.events.size());
    EXPECT_EQ(got.events[next].kind, Kind::kSafetyZone);
    const Eigen::Vector3d local =
        pose.rotation.transpose() * (got.events[next].point - pose.position);
    EXPECT_TRUE(zone->Contains(local)) << "the zone's witness is not in the zone";
    ++next;
  }
  for (size_t k = 0; k < vehicle.parts.size(); ++k) {
    if (want.kind[k] < 0) continue;
    ASSERT_LT(next, got.events.size()) << "part " << k << " missed";
    const CollisionEvent& event = got.events[next++];
    EXPECT_EQ(event.index, static_cast<int>(k));
    EXPECT_EQ(static_cast<int>(event.kind), want.kind[k]) << "part " << k;
    const Eigen::Vector3d local = pose.rotation.transpose() * (event.point - pose.position);
    EXPECT_TRUE(vehicle.parts[k].box.Contains(local)) << "witness outside part " << k;
  }
  EXPECT_EQ(next, got.events.size()) << "events the brute force does not find";
  if (want.clearance >= cap) {
    EXPECT_FALSE(got.clearance.has_value());
  } else {
    ASSERT_TRUE(got.clearance.has_value());
    EXPECT_NEAR(*got.clearance, want.clearance, 1e-9);
  }
}

// Points on the hulls' vertices, edges and faces and on the zone's boundary at `pose`, in the
// world; and random ones around it.
std::vector<Eigen::Vector3d> AdversarialPoints(const Vehicle& vehicle, const VehiclePose& pose,
                                               std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Eigen::Vector3d> local;
  for (const VehiclePart& part : vehicle.parts) {
    const ConvexHull& hull = part.hull;
    local.push_back(hull.vertices[random() % hull.vertices.size()]);
    const std::array<int, 3>& t = hull.triangles[random() % hull.triangles.size()];
    const double u = unit(random), v = unit(random) * (1 - u);
    local.push_back(hull.vertices[t[0]] * (1 - u - v) + hull.vertices[t[1]] * u +
                    hull.vertices[t[2]] * v);                                  // on a face
    local.push_back(hull.vertices[t[0]] * (1 - u) + hull.vertices[t[1]] * u);  // on an edge
    // Just outside a face: in the box, maybe, but not in the hull.
    const HullPlane& plane = hull.planes[&t - hull.triangles.data()];
    local.push_back(local.back() + plane.normal * (0.001 + 0.05 * unit(random)));
    local.push_back(part.box.Corners()[random() % 8]);  // a box corner: part_obb
  }
  for (const SafetyZone& zone : vehicle.zones) {
    const size_t n = zone.polygon().size();
    const size_t i = random() % n;
    const Eigen::Vector2d a = zone.polygon()[i], b = zone.polygon()[(i + 1) % n];
    const Eigen::Vector2d on_edge = a + (b - a) * unit(random);
    local.emplace_back(on_edge.x(), on_edge.y(), zone.z_max());
    local.emplace_back(a.x(), a.y(), zone.z_min());
  }
  std::vector<Eigen::Vector3d> world;
  for (const Eigen::Vector3d& p : local) world.push_back(pose.rotation * p + pose.position);
  for (int i = 0; i < 200; ++i) {
    world.push_back(pose.position + Eigen::Vector3d(8 * unit(random) - 4, 8 * unit(random) - 4,
                                                    3 * unit(random) - 0.2));
  }
  return world;
}

// A pose in [0, spread]² at height 0.3 with a random heading on a floor tilted up to ~6°; level:
// heading +x on a flat floor (the boxes' faces then parallel to the index's cells).
VehiclePose RandomPose(std::mt19937& random, double spread, bool level) {
  std::uniform_real_distribution<double> unit(0, 1);
  const Eigen::Vector3d position(spread * unit(random), spread * unit(random), 0.3);
  if (level) return {.position = position};
  const double heading = 2 * 3.14159265 * unit(random);
  const Eigen::Vector3d up =
      Eigen::Vector3d(0.2 * unit(random) - 0.1, 0.2 * unit(random) - 0.1, 1).normalized();
  return {.position = position,
          .rotation = FrameOnFloor({std::cos(heading), std::sin(heading), 0}, up)};
}

// A random vehicle at `poses` random poses (RandomPose) with the adversarial points of each,
// and, with `cluster` > 0, that many points in a random box somewhere in its reach at each:
// poses that hit it in a few cells only, and others that miss every part and get a clearance.
struct Scene {
  Vehicle vehicle;
  std::vector<VehiclePose> poses = {};
  std::vector<Eigen::Vector3d> points = {};
};
Scene RandomScene(std::mt19937& random, int poses, double spread, bool level, int cluster) {
  std::uniform_real_distribution<double> unit(0, 1);
  Scene scene{.vehicle = testing::RandomVehicle(random)};
  for (int p = 0; p < poses; ++p) {
    const VehiclePose pose = RandomPose(random, spread, level);
    for (const Eigen::Vector3d& q : AdversarialPoints(scene.vehicle, pose, random)) {
      scene.points.push_back(q);
    }
    const Eigen::Vector3d centre =
        pose.position +
        Eigen::Vector3d(5 * unit(random) - 2.5, 5 * unit(random) - 2.5, 2.5 * unit(random));
    const double size = 0.05 + 0.5 * unit(random);
    for (int i = 0; i < cluster; ++i) {
      scene.points.push_back(centre + size * Eigen::Vector3d(unit(random) - 0.5, unit(random) - 0.5,
                                                             unit(random) - 0.5));
    }
    scene.poses.push_back(pose);
  }
  return scene;
}

// Every pose of `scene` checked on `index` against the brute force, with and without clearances.
void ExpectSameAsBruteForce(const Scene& scene, const CorridorIndex& index, double cap) {
  const SafetyZone* zone = &scene.vehicle.zones[0];
  for (bool clearance : {false, true}) {
    const PoseChecker checker(scene.vehicle, index, {.clearance = clearance, .clearance_cap = cap});
    for (const VehiclePose& pose : scene.poses) {
      SCOPED_TRACE(::testing::Message() << "clearance " << clearance);
      Expected want = BruteForce(scene.vehicle, zone, pose, scene.points, cap);
      if (!clearance) want.clearance = cap;  // none asked: none given
      ExpectSame(scene.vehicle, zone, pose, checker.Check(pose, zone), want, cap);
    }
  }
}

TEST(BruteForceTest, RandomVehiclesPosesAndBoundaryPoints) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    const Scene scene = RandomScene(random, 20, 4, false, 0);
    ExpectSameAsBruteForce(scene, CorridorIndex::Build(scene.points, 0.05 + 0.3 * unit(random)),
                           1.0);
  }
}

// Points dense enough, and cells small enough, that whole cells lie inside the parts' hulls and
// boxes and outside them: the cell-level decisions against the brute force, clearances too.
TEST(BruteForceTest, DensePointsDecidedByWholeCells) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 12; ++trial) {
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    const Scene scene = RandomScene(random, 8, 6, trial % 3 == 0, 1500);
    ExpectSameAsBruteForce(scene, CorridorIndex::Build(scene.points, 0.02 + 0.1 * unit(random)),
                           0.5);
  }
}

// A point exactly on a hull's vertex, edge or face is a collision with the part.
TEST(BruteForceTest, BoundaryPointsCountAsInside) {
  std::mt19937 random(3);
  const Vehicle vehicle = testing::RandomVehicle(random);
  const VehiclePose pose{.position = Eigen::Vector3d(1, 2, 0.5),
                         .rotation = FrameOnFloor({1, 1, 0}, Eigen::Vector3d(0.1, 0, 1))};
  for (const VehiclePart& part : vehicle.parts) {
    for (const Eigen::Vector3d& v : part.hull.vertices) {
      const CorridorIndex index = CorridorIndex::Build({pose.rotation * v + pose.position}, 0.1);
      const PoseResult result =
          PoseChecker(vehicle, index, {.clearance = false}).Check(pose, nullptr);
      bool found = false;
      for (const CollisionEvent& e : result.events) {
        found |= e.kind == Kind::kPart && vehicle.parts[e.index].name == part.name;
      }
      EXPECT_TRUE(found) << part.name << " vertex " << v.transpose();
    }
  }
}

// Along whole paths on a slope: the corridors must hold every point the vehicle can reach.
TEST(BruteForceTest, PathCorridorsLoseNoPoint) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0, 1);
  const FloorSurface floor = testing::PlaneFloor(0.05, -0.03, 1.0);
  const Vehicle vehicle = testing::RandomVehicle(random);
  PathDocument path{.step = 0.25};
  path.segments.push_back({.points = {{-5, -5}, {5, 2}}, .safety_zone = "zone"});
  path.segments.push_back({.type = PathSegmentSpec::Type::kCurve,
                           .points = {{5, 2}, {6, 3}, {6.5, 4.5}, {6, 6}},
                           .direction = TravelDirection::kBackward});
  PointBlock block;
  for (int i = 0; i < 20000; ++i) {
    const double x = -12 + 26 * unit(random), y = -12 + 26 * unit(random);
    block.x.push_back(x);
    block.y.push_back(y);
    block.z.push_back(*floor.HeightAt(x, y) - 0.5 + 5 * unit(random));
  }
  PointCloudCorridors source(&block, &floor, {.floor_margin = 0.01, .index_cell = 0.2});
  absl::StatusOr<PathCheck> check = CheckPath(vehicle, path, floor, source, {.threads = 2});
  ASSERT_TRUE(check.ok()) << check.status();
  std::vector<Eigen::Vector3d> environment;
  for (size_t i = 0; i < block.size(); ++i) {
    const Eigen::Vector3d p(block.x[i], block.y[i], block.z[i]);
    if (EnvironmentFilter(p, *floor.HeightAt(p.x(), p.y()), 0.01)) environment.push_back(p);
  }
  int colliding = 0;
  for (size_t i = 0; i < check->poses.size(); ++i) {
    const VehiclePose& pose = check->poses[i];
    const SafetyZone* zone = pose.segment == 0 ? &vehicle.zones[0] : nullptr;
    ExpectSame(vehicle, zone, pose, check->results[i],
               BruteForce(vehicle, zone, pose, environment, 1.0), 1.0);
    colliding += !check->results[i].events.empty();
  }
  EXPECT_GT(colliding, 0);  // the test must be able to see a collision
  EXPECT_EQ(check->summary.poses_in_collision, colliding);
}

}  // namespace
}  // namespace scanforge
