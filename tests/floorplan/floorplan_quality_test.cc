// The floor plan against the simulator's layout: key points, obstacle and free-floor IoU, moving
// objects, on surveys at the thesis's resolution and sparse ones.
#include "tools/evaluate/floorplan_quality.h"

#include <cstdio>
#include <string>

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
};

void PrintTo(const Cell& cell, std::ostream* out) { *out << cell.name; }

class FloorplanQualityTest : public ::testing::TestWithParam<Cell> {};

TEST_P(FloorplanQualityTest, PlanMatchesTheLayout) {
  const Cell& cell = GetParam();
  TempDir dir;
  simulate::SurveyOptions scene = QualityScene(cell.length, cell.width, cell.step_mrad);
  scene.stations.spacing = cell.spacing;
  absl::StatusOr<FloorplanQuality> quality =
      EvaluateFloorplan(scene, FloorplanOptions(), dir.path());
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
}

INSTANTIATE_TEST_SUITE_P(Surveys, FloorplanQualityTest,
                         ::testing::Values(Cell{"2mrad", 16, 12, 2, 6, 0.95, 0.97, 0.01, 0.03, 0.9},
                                           Cell{"10mrad", 24, 16, 10, 8, 0.90, 0.95, 0.02, 0.06,
                                                0.6}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace scanforge
