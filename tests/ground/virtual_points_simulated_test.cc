// Virtual points on a simulated warehouse survey, tiled as ingest does (SimulateIntoStore), then
// each station's virtual point against the simulator's true floor height under the tripod.
#include <cmath>

#include "common/survey/survey_reader.h"
#include "gtest/gtest.h"
#include "services/ground/virtual_point_filter.h"
#include "services/ground/virtual_points.h"
#include "tests/testing/test_store.h"
#include "tools/evaluate/ground_quality.h"

namespace scanforge {
namespace {

TEST(VirtualPointsSimulatedTest, StationFloorHeightsWithinAFewMillimetres) {
  TestStore test_store;
  simulate::SurveyOptions options;
  options.scanner.step_mrad = 4;  // coarse, but thousands of returns in the band
  options.stations.count = 6;
  absl::StatusOr<simulate::SurveyResult> survey =
      SimulateIntoStore(options, test_store.store.get(), "sim");
  ASSERT_TRUE(survey.ok()) << survey.status();
  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(test_store.store.get(), "sim");
  ASSERT_TRUE(reader.ok()) << reader.status();

  std::vector<VirtualPoint> points;
  for (uint32_t i = 0; i < reader->record().scan_count(); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = reader->Scan(i);
    ASSERT_TRUE(scan.ok()) << scan.status();
    absl::StatusOr<VirtualPoint> point = ExtractVirtualPoint(*scan, VirtualPointOptions());
    ASSERT_TRUE(point.ok()) << point.status();
    EXPECT_GT(point->band_count, 1000u);
    // Δh = 5 mm bins, 1 mm range noise, floors sloped up to 2 % across the band's footprint.
    EXPECT_NEAR(point->point.z(), survey->stations[i].floor_z, 0.006) << "station " << i;
    points.push_back(*point);
  }
  ScoreVirtualPoints(points);
  VirtualPointSelection selection = FilterVirtualPoints(points, VirtualPointFilterOptions());
  // Every station stands on the (continuous, <= 2 % sloped) floor, so none is an outlier.
  EXPECT_EQ(selection.inliers.size(), points.size());
}

}  // namespace
}  // namespace scanforge
