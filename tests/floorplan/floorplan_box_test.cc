// The floor plan on scenes of boxes scanned by ideal scanners: occlusion, moving people and bad
// input with geometry known exactly.
#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>

#include "common/store/blob_store.h"
#include "common/store/local_store.h"
#include "common/store/rocks_database.h"
#include "common/util/clock.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/floorplan/floorplan.h"
#include "tests/floorplan/box_scene.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

constexpr double kRoom = 12;

class FloorplanBoxTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<std::unique_ptr<RocksDatabase>> db =
        RocksDatabase::Open(dir_.path() + "/db", RocksDatabaseOptions());
    ASSERT_TRUE(db.ok()) << db.status();
    db_ = *std::move(db);
    blobs_ = std::make_unique<BlobStore>(db_.get(), Clock::Real());
    store_ = std::make_unique<LocalStore>(db_.get(), blobs_.get(), nullptr);
    HeightGrid flat(GridFrame{
        .origin_x = -1, .origin_y = -1, .resolution = 0.025, .width = 560, .height = 560});
    std::fill(flat.values().begin(), flat.values().end(), 0.0f);
    floor_ = FloorSurface(std::move(flat));
  }

  absl::StatusOr<FloorPlan> Plan(const BoxScene& scene, const FloorplanOptions& options) {
    const std::string id = "s" + std::to_string(++surveys_);
    absl::StatusOr<v1::SurveyRecord> record = WriteBoxSurvey(scene, store_.get(), id);
    if (!record.ok()) return record.status();
    absl::StatusOr<SurveyReader> survey = SurveyReader::Open(store_.get(), id);
    if (!survey.ok()) return survey.status();
    return GenerateFloorPlan(*survey, floor_, options, dir_.path() + "/scratch" + id,
                             FloorplanMonitor{});
  }

  TempDir dir_;
  std::unique_ptr<RocksDatabase> db_;
  std::unique_ptr<BlobStore> blobs_;
  std::unique_ptr<LocalStore> store_;
  FloorSurface floor_;
  int surveys_ = 0;
};

// A polyline of `layer` whose bounds are `box` within `tolerance`, if any.
const Polyline* Outline(const FloorplanLayer& layer, const Eigen::AlignedBox2d& box,
                        double tolerance) {
  for (const Polyline& line : layer.polylines) {
    Eigen::AlignedBox2d bounds;
    for (const Eigen::Vector2d& p : line.points) bounds.extend(p);
    if ((bounds.min() - box.min()).cwiseAbs().maxCoeff() <= tolerance &&
        (bounds.max() - box.max()).cwiseAbs().maxCoeff() <= tolerance) {
      return &line;
    }
  }
  return nullptr;
}

// A full-height column at the room's centre, pallets on its four sides hiding its lower metre
// from every station, a free gap between them (thesis Fig. 4.15).
BoxScene OccludedColumn() {
  BoxScene scene;
  AddRoom(scene, kRoom, kRoom, 6);
  const double c = kRoom / 2;
  scene.boxes.emplace_back(Eigen::Vector3d(c - 0.2, c - 0.2, 0),
                           Eigen::Vector3d(c + 0.2, c + 0.2, 6));
  scene.boxes.emplace_back(Eigen::Vector3d(c - 0.5, c + 0.5, 0),
                           Eigen::Vector3d(c + 0.5, c + 1.3, 1.2));
  scene.boxes.emplace_back(Eigen::Vector3d(c - 0.5, c - 1.3, 0),
                           Eigen::Vector3d(c + 0.5, c - 0.5, 1.2));
  scene.boxes.emplace_back(Eigen::Vector3d(c + 0.5, c - 0.5, 0),
                           Eigen::Vector3d(c + 1.3, c + 0.5, 1.2));
  scene.boxes.emplace_back(Eigen::Vector3d(c - 1.3, c - 0.5, 0),
                           Eigen::Vector3d(c - 0.5, c + 0.5, 1.2));
  for (const Eigen::Vector2d& s : {Eigen::Vector2d(c, c + 4), Eigen::Vector2d(c, c - 4),
                                   Eigen::Vector2d(c + 4, c), Eigen::Vector2d(c - 4, c)}) {
    scene.stations.emplace_back(s.x(), s.y(), 1.8);
  }
  return scene;
}

TEST_F(FloorplanBoxTest, AColumnHiddenBelowByPalletsIsDrawnOnlyByTheDefault) {
  const double c = kRoom / 2;
  const Eigen::AlignedBox2d column(Eigen::Vector2d(c - 0.2, c - 0.2),
                                   Eigen::Vector2d(c + 0.2, c + 0.2));
  FloorplanOptions options;
  options.height_limits = {0.8};  // below the pallets' tops: the column's slab is never seen
  absl::StatusOr<FloorPlan> structural = Plan(OccludedColumn(), options);
  ASSERT_TRUE(structural.ok()) << structural.status();
  // Within a voxel: no point of the column lies in the slab, so (4.3) has nothing to snap to.
  EXPECT_NE(Outline(structural->layers[0], column, options.voxel_size + 0.001), nullptr)
      << "the structural elements draw the column";

  options.unknown = UnknownSpace::kEmpty;
  absl::StatusOr<FloorPlan> empty = Plan(OccludedColumn(), options);
  ASSERT_TRUE(empty.ok()) << empty.status();
  EXPECT_EQ(Outline(empty->layers[0], column, 0.10), nullptr) << "unknown = empty loses it";

  options.unknown = UnknownSpace::kOccupied;
  absl::StatusOr<FloorPlan> occupied = Plan(OccludedColumn(), options);
  ASSERT_TRUE(occupied.ok()) << occupied.status();
  EXPECT_EQ(Outline(occupied->layers[0], column, 0.10), nullptr)
      << "unknown = occupied merges it with the pallets and the gap";
}

TEST_F(FloorplanBoxTest, APersonInOneScanLeavesNoObstacle) {
  BoxScene scene;
  AddRoom(scene, kRoom, kRoom, 6);
  for (const Eigen::Vector2d& s : {Eigen::Vector2d(3, 3), Eigen::Vector2d(9, 3),
                                   Eigen::Vector2d(3, 9), Eigen::Vector2d(9, 9)}) {
    scene.stations.emplace_back(s.x(), s.y(), 1.8);
  }
  const Eigen::AlignedBox3d person(Eigen::Vector3d(5.8, 5.8, 0), Eigen::Vector3d(6.2, 6.2, 1.8));
  scene.transient.emplace_back(1, person);
  absl::StatusOr<FloorPlan> plan = Plan(scene, FloorplanOptions());
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_GT(plan->moving_points, 100u);
  EXPECT_EQ(plan->moving_points, plan->moving_points_per_scan[1]);
  for (const Polyline& line : plan->layers[0].polylines) {
    for (const Eigen::Vector2d& p : line.points) {
      EXPECT_GT((p - Eigen::Vector2d(6, 6)).cwiseAbs().maxCoeff(), 0.5)
          << "a contour at the person's place";
    }
  }
  // The room is still there: its inner outline at the walls.
  EXPECT_NE(
      Outline(plan->layers[0],
              Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(kRoom, kRoom)), 0.01),
      nullptr);
}

// The rays are traced a batch at a time: any batch gives the same grid, moving points and plan;
// and the plan is the same on every run (contours were once followed in a hash map's order,
// which split diagonal touches and anchored the simplification differently from run to run).
TEST_F(FloorplanBoxTest, OneSurveyGivesOnePlanWhateverTheTracingBatch) {
  BoxScene scene;
  AddRoom(scene, kRoom, kRoom, 6);
  for (const Eigen::Vector2d& s : {Eigen::Vector2d(3, 3), Eigen::Vector2d(9, 9)}) {
    scene.stations.emplace_back(s.x(), s.y(), 1.8);
  }
  scene.transient.emplace_back(
      1, Eigen::AlignedBox3d(Eigen::Vector3d(5.8, 5.8, 0), Eigen::Vector3d(6.2, 6.2, 1.8)));
  absl::StatusOr<FloorPlan> whole = Plan(scene, FloorplanOptions());
  ASSERT_TRUE(whole.ok()) << whole.status();
  FloorplanOptions batched;
  batched.trace_batch_rays = 997;
  absl::StatusOr<FloorPlan> plan = Plan(scene, batched);
  ASSERT_TRUE(plan.ok()) << plan.status();
  ASSERT_GT(whole->rays, 100u * 997);
  EXPECT_EQ(plan->voxels_full, whole->voxels_full);
  EXPECT_EQ(plan->voxels_empty, whole->voxels_empty);
  EXPECT_EQ(plan->voxels_unknown, whole->voxels_unknown);
  EXPECT_GT(whole->moving_points, 100u);
  EXPECT_EQ(plan->moving_voxels, whole->moving_voxels);
  EXPECT_EQ(plan->structural.pixels, whole->structural.pixels);
  ASSERT_EQ(plan->layers.size(), whole->layers.size());
  for (size_t l = 0; l < whole->layers.size(); ++l) {
    EXPECT_EQ(plan->layers[l].image.pixels, whole->layers[l].image.pixels) << "image";
    EXPECT_EQ(plan->layers[l].projected_points, whole->layers[l].projected_points);
    EXPECT_EQ(plan->layers[l].vertices_refined, whole->layers[l].vertices_refined);
    ASSERT_EQ(plan->layers[l].polylines.size(), whole->layers[l].polylines.size());
    for (size_t i = 0; i < whole->layers[l].polylines.size(); ++i) {
      EXPECT_EQ(plan->layers[l].polylines[i].points, whole->layers[l].polylines[i].points);
    }
  }
  batched.trace_batch_rays = 0;
  EXPECT_EQ(Plan(scene, batched).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(FloorplanBoxTest, ScansWithoutOriginsAreRefused) {
  BoxScene scene = OccludedColumn();
  scene.write_origins = false;
  absl::StatusOr<FloorPlan> plan = Plan(scene, FloorplanOptions());
  EXPECT_EQ(plan.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(plan.status().message(), ::testing::HasSubstr("origin"));
}

TEST_F(FloorplanBoxTest, AHeightLimitBelowTheVoxelIsRefused) {
  FloorplanOptions options;
  options.height_limits = {0.04};
  absl::StatusOr<FloorPlan> plan = Plan(OccludedColumn(), options);
  EXPECT_EQ(plan.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(plan.status().message(), ::testing::HasSubstr("height_limits"));
}

}  // namespace
}  // namespace scanforge
