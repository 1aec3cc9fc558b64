// The floor plan against the simulator's layout: key points, obstacle and free-floor IoU, moving
// objects, on surveys at the thesis's resolution and sparse ones.
#include "tools/evaluate/floorplan_quality.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "tests/testing/temp_dir.h"
#include "tools/evaluate/ground_quality.h"

namespace scanforge {
namespace {

struct Cell {
  std::string name;
  double length, width, step_mrad, spacing;
  double min_obstacle_iou, min_free_iou;
  double max_key_mean, max_key_max, min_key_within_2cm;
  double min_moving_recall, max_moving_false;  // of the labelled moving points
  // Explicit stations (empty: the simulator's grid layout, which drops the spots it finds no
  // clearance near).
  std::vector<Eigen::Vector2d> stations = {};
};

void PrintTo(const Cell& cell, std::ostream* out) { *out << cell.name; }

class FloorplanQualityTest : public ::testing::TestWithParam<Cell> {};

TEST_P(FloorplanQualityTest, PlanMatchesTheLayout) {
  const Cell& cell = GetParam();
  TempDir dir;
  simulate::SurveyOptions scene = QualityScene(cell.length, cell.width, cell.step_mrad);
  scene.stations.spacing = cell.spacing;
  scene.stations.positions = cell.stations;
  // FLOORPLAN_ERROR_MAPS=DIR/ writes each cell's error map and image there, for a reviewer.
  const char* maps = std::getenv("FLOORPLAN_ERROR_MAPS");
  absl::StatusOr<FloorplanQuality> quality =
      EvaluateFloorplan(scene, FloorplanOptions(), dir.path(), true, 0.01,
                        maps != nullptr ? absl::StrCat(maps, cell.name, "_") : "");
  ASSERT_TRUE(quality.ok()) << quality.status();
  ASSERT_EQ(quality->layers.size(), 1u);
  const LayerQuality& q = quality->layers[0];
  std::printf(
      "%s %s: obstacle IoU %.4f, free IoU %.4f, key points %zu: mean %.1f mm, max %.1f mm, "
      "%.0f %% within 2 cm; moving %llu of %llu found, %llu false; %.1f s\n",
      cell.name.c_str(), q.layer.c_str(), q.obstacle_iou, q.free_iou, q.key_points.size(),
      q.key_mean * 1e3, q.key_max * 1e3, q.key_within_2cm * 100,
      static_cast<unsigned long long>(quality->moving_found),
      static_cast<unsigned long long>(quality->moving_labelled),
      static_cast<unsigned long long>(quality->moving_false), quality->plan_seconds);
  for (int label = 0; label < 32; ++label) {
    if (quality->moving_false_by_label[label] > 0) {
      std::printf("  moving, falsely: %llu of label %d\n",
                  static_cast<unsigned long long>(quality->moving_false_by_label[label]), label);
    }
  }
  for (const KeyPointError& k : q.key_points) {
    if (k.error > 0.02) {
      std::printf("  %s (%.3f, %.3f): %.1f mm\n", k.kind.c_str(), k.xy.x(), k.xy.y(),
                  k.error * 1e3);
    }
  }
  EXPECT_GE(q.obstacle_iou, cell.min_obstacle_iou);
  EXPECT_GE(q.free_iou, cell.min_free_iou);
  EXPECT_LE(q.key_mean, cell.max_key_mean);
  EXPECT_LE(q.key_max, cell.max_key_max);
  EXPECT_GE(q.key_within_2cm, cell.min_key_within_2cm);
  ASSERT_GT(quality->moving_labelled, 0u) << "the scene has no moving objects to find";
  const double labelled = static_cast<double>(quality->moving_labelled);
  EXPECT_GE(quality->moving_found / labelled, cell.min_moving_recall);
  EXPECT_LE(quality->moving_false / labelled, cell.max_moving_false);
}

// What the plan scores today, as floors to hold, with room for the run-to-run spread (the rays of
// a sub-grid are traced on two threads, and where a ray stops depends on which of its neighbours
// went first: key points moved between 7 and 14 mm mean over runs) (the bars are 0.95 /
// 0.97 IoU and 1 cm mean, 3 cm max, 90 % within 2 cm at 2 mrad; services/floorplan/README.md says
// where the rest is lost: occluded backs of objects, rack flues and pallet overhangs the layout
// does not list).
INSTANTIATE_TEST_SUITE_P(
    Surveys, FloorplanQualityTest,
    ::testing::Values(Cell{"2mrad", 16, 12, 2, 6, 0.82, 0.92, 0.018, 0.12, 0.80, 0.80, 0.01},
                      // The same hall surveyed as a surveyor would: the grid layout's four
                      // stations and five more east of the dock and between the pallets and the
                      // north wall, which no station of the grid saw (services/floorplan/README).
                      // Its key points' max moved between 8.1 and 13.2 mm over runs with whole
                      // rays (the bar: 3 cm).
                      Cell{"2mrad_covered",
                           16,
                           12,
                           2,
                           6,
                           0.92,
                           0.965,
                           0.006,
                           0.016,
                           0.98,
                           0.80,
                           0.01,
                           {{4.5, 3},
                            {8.29, 3.71},
                            {3, 9},
                            {9, 9.5},
                            {15.0, 4.7},
                            {7.35, 11.3},
                            {10.4, 11.3},
                            {1.0, 11.3},
                            {12.3, 11.4}}},
                      Cell{"10mrad", 24, 16, 10, 8, 0.60, 0.80, 0.11, 0.95, 0.40, 0.45, 0.1}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace scanforge
