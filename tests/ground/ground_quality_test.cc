// The ground segmentation end to end on a simulated warehouse with ground truth: point-wise
// precision, recall and F1 against the simulator's labels, and the height grid against the
// true floor (issue: precision >= 0.999, recall >= 0.998, F1 >= 0.999 on the labels as they are
// and on the tolerant ones, grid within 3 mm).
#include "tools/evaluate/ground_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "absl/strings/str_format.h"
#include "gtest/gtest.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

double EnvOr(const char* name, double fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::atof(value) : fallback;
}

TEST(GroundQualityTest, SimulatedWarehouse) {
  TempDir dir;
  simulate::SurveyOptions scene = QualityScene(
      EnvOr("GROUND_LENGTH", 20), EnvOr("GROUND_WIDTH", 14), EnvOr("GROUND_STEP_MRAD", 1.2));
  scene.stations.spacing = EnvOr("GROUND_SPACING", 7);
  absl::StatusOr<GroundQuality> quality =
      EvaluateGround(scene, GroundOptions(), dir.path(), std::getenv("GROUND_DUMP") != nullptr);
  ASSERT_TRUE(quality.ok()) << quality.status();
  const Confusion& strict = quality->confusion;
  const Confusion& c = quality->tolerant;
  for (const GroundPhase& phase : quality->result.phases) {
    std::printf("%-22s %12llu -> %12llu  %.3f s\n", phase.name.c_str(),
                static_cast<unsigned long long>(phase.points_in),
                static_cast<unsigned long long>(phase.points_out), phase.seconds);
  }
  std::printf("strict labels: precision %.5f recall %.5f F1 %.5f\n", strict.precision(),
              strict.recall(), strict.f1());
  std::printf(
      "points %llu  precision %.5f recall %.5f F1 %.5f  grid rms %.2f p99 %.2f max %.2f mm"
      " (%lld cells)  segment %.2f s classify %.2f s\n",
      static_cast<unsigned long long>(c.total()), c.precision(), c.recall(), c.f1(),
      quality->grid.rms * 1e3, quality->grid.p99 * 1e3, quality->grid.max * 1e3,
      static_cast<long long>(quality->grid.cells), quality->segment_seconds,
      quality->classify_seconds);
  std::printf("  %s\n", c.LostSummary().c_str());
  for (int label = 0; label < 32; ++label) {
    if (c.points_by_label[label] == 0) continue;
    std::printf("  label %2d: %llu points, %llu false positives, %llu false negatives\n", label,
                static_cast<unsigned long long>(c.points_by_label[label]),
                static_cast<unsigned long long>(c.false_positive_by_label[label]),
                static_cast<unsigned long long>(c.false_negative_by_label[label]));
  }
  std::printf("%s\n", quality->breakdown.Format().c_str());
  for (const std::string& w : quality->result.warnings) std::printf("  warning: %s\n", w.c_str());
  if (const char* dump = std::getenv("GROUND_DUMP"); dump != nullptr) {
    // Where the mistakes are, 2 cm pixels: lost floor points red (normals) or blue (not
    // reached), other points taken for ground green.
    const double res = 0.02;
    const int w = static_cast<int>(scene.scene.hall.length / res) + 1;
    const int h = static_cast<int>(scene.scene.hall.width / res) + 1;
    cv::Mat image(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
    for (const auto& p : quality->lost) {
      const int px = static_cast<int>(p.x / res), py = h - 1 - static_cast<int>(p.y / res);
      if (px < 0 || py < 0 || px >= w || py >= h) continue;
      image.at<cv::Vec3b>(py, px) = p.verdict == PointVerdict::kSteepNormal  ? cv::Vec3b(0, 0, 255)
                                    : p.verdict == PointVerdict::kNotReached ? cv::Vec3b(255, 0, 0)
                                                                             : cv::Vec3b(0, 160, 0);
    }
    cv::imwrite(dump, image);
  }
  EXPECT_GE(strict.precision(), 0.999);
  EXPECT_GE(strict.recall(), 0.998);
  EXPECT_GE(strict.f1(), 0.999);
  EXPECT_GE(c.precision(), 0.999);
  EXPECT_GE(c.recall(), 0.998);
  EXPECT_GE(c.f1(), 0.999);
  EXPECT_LE(quality->grid.p99, 0.003);
}

}  // namespace
}  // namespace scanforge
