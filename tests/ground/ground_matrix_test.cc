// The small robustness matrix: the job's defaults (lengths from the point spacing, ramps) on
// surveys unlike the dense ones the method was first tuned on. bench/ground/matrix.sh runs the
// full matrix against PCL's PMF; these cells keep what it measured from slipping.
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
  double min_f1;
  // Scene changes on top of QualityScene.
  void (*adjust)(simulate::SurveyOptions&) = nullptr;
  double min_ramp_recall = 0;  // on label kRamp, when the cell has a steep ramp
  double max_grid_rms = 0.003;
};

void PrintTo(const Cell& cell, std::ostream* out) { *out << cell.name; }

class GroundMatrixTest : public ::testing::TestWithParam<Cell> {};

TEST_P(GroundMatrixTest, DefaultsHoldTheirScore) {
  const Cell& cell = GetParam();
  TempDir dir;
  simulate::SurveyOptions scene = QualityScene(cell.length, cell.width, cell.step_mrad);
  scene.stations.spacing = cell.spacing;
  if (cell.adjust != nullptr) cell.adjust(scene);
  absl::StatusOr<GroundQuality> quality =
      EvaluateGround(scene, GroundOptions(), dir.path(), false, /*derive_lengths=*/true);
  ASSERT_TRUE(quality.ok()) << quality.status();
  const Confusion& c = quality->confusion;
  std::printf("%s: precision %.4f recall %.4f F1 %.4f, tau %.3f m, grid rms %.2f mm\n",
              cell.name.c_str(), c.precision(), c.recall(), c.f1(), quality->options.grow_radius,
              quality->grid.rms * 1e3);
  EXPECT_GE(c.f1(), cell.min_f1);
  EXPECT_LE(quality->grid.rms, cell.max_grid_rms);
  if (cell.min_ramp_recall > 0) {
    const int ramp = static_cast<int>(simulate::Label::kRamp);
    const double points = static_cast<double>(c.points_by_label[ramp]);
    ASSERT_GT(points, 1000) << "the cell has no ramp to score";
    const double recall = 1 - c.false_negative_by_label[ramp] / points;
    std::printf("  ramp recall %.4f\n", recall);
    EXPECT_GE(recall, cell.min_ramp_recall);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Surveys, GroundMatrixTest,
    ::testing::Values(
        // The bar at ≤ 2.5 mrad is 0.999: measured 0.9990 (bench/ground/README.md).
        Cell{"2_5mrad", 16, 12, 2.5, 7, 0.9985}, Cell{"5mrad", 16, 12, 5, 6, 0.998},
        Cell{"15mrad", 24, 16, 15, 8, 0.996},
        Cell{"registration_tilt", 16, 12, 5, 6, 0.998,
             [](simulate::SurveyOptions& s) {
               s.max_registration_shift = 0.002;
               s.max_registration_turn_deg = 0.005;
               s.scanner.max_tilt_deg = 0.02;
             }},
        // Half the edge rays blend (a wall's or a pallet's foot with the floor: mixed pixels
        // count as not floor, even within a millimetre of it), a scanner twice as noisy as the
        // job's rated 1 mm.
        Cell{"mixed_pixels_outliers", 16, 12, 5, 6, 0.995,
             [](simulate::SurveyOptions& s) {
               s.scanner.mixed_pixel_fraction = 0.5;
               s.scanner.outlier_fraction = 1e-4;
               s.scanner.range_noise = 0.002;
             }},
        // Like the first survey: 8 mrad stations 10 m apart in a 30 x 20 m hall, a
        // 2 mm + 10 ppm scanner, mixed pixels, outliers, tilt. Its far floor is single scan
        // rings whose range noise spreads them 2 mm across (NormalFilterTest.AJitteredScanRing).
        Cell{"8mrad_noisy", 30, 20, 8, 10, 0.995,
             [](simulate::SurveyOptions& s) {
               s.scanner.range_noise = 0.002;
               s.scanner.range_noise_per_m = 1e-5;
               s.scanner.mixed_pixel_fraction = 0.5;
               s.scanner.outlier_fraction = 1e-4;
               s.scanner.max_tilt_deg = 0.02;
             }},
        // The simulator's own floor: 2 % sections, a 3 cm drain with 20 % flanks (not floor at
        // s = 0.15), and a 15 % ramp with a station at its foot, whose ring of band returns lies
        // partly on the ramp (services/ground/README.md, Ramps). The grid's error is a pallet
        // standing on the ramp whose top is flush with the raised level it leads to.
        Cell{"ramp15", 16, 12, 5, 6, 0.995,
             [](simulate::SurveyOptions& s) {
               s.scene.floor = simulate::FloorOptions();
               s.scene.floor.ramp_slope = 0.15;
             },
             0.99}),
    [](const ::testing::TestParamInfo<Cell>& info) { return info.param.name; });

}  // namespace
}  // namespace scanforge
