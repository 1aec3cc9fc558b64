#include "tools/simulate/survey.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "absl/strings/str_format.h"
#include "tests/simulate/collecting_sink.h"
#include "tools/simulate/scan_grid.h"

namespace scanforge::simulate {
namespace {

// The full default warehouse at a coarse 20 mrad: ~41 k rays a scan.
SurveyOptions WarehouseSurvey(int stations) {
  SurveyOptions options;
  options.scanner.step_mrad = 20;
  options.stations.count = stations;
  return options;
}

size_t Hash(const CollectingSink& sink) {
  size_t h = 0;
  const auto mix = [&h](size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
  for (const CollectingSink::Scan& scan : sink.scans) {
    for (size_t i = 0; i < scan.points.size(); ++i) {
      mix(std::hash<double>()(scan.points.x[i]));
      mix(std::hash<double>()(scan.points.y[i]));
      mix(std::hash<double>()(scan.points.z[i]));
      mix(std::hash<float>()(scan.points.intensity[i]));
      mix(static_cast<size_t>(scan.points.row[i]) << 20 | scan.points.column[i]);
      mix(scan.labels[i]);
    }
  }
  return h;
}

TEST(SurveyTest, MovingObjectsAppearInTheirOneScanOnly) {
  CollectingSink sink;
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(WarehouseSurvey(5), sink);
  ASSERT_TRUE(survey.ok()) << survey.status();
  ASSERT_EQ(sink.scans.size(), 5u);
  const std::vector<MovingObject>& objects = survey->warehouse.moving_objects;
  int assigned = 0;
  int64_t moving_points = 0;
  for (size_t s = 0; s < sink.scans.size(); ++s) {
    const CollectingSink::Scan& scan = sink.scans[s];
    for (size_t i = 0; i < scan.points.size(); ++i) {
      if (static_cast<Label>(scan.labels[i]) != Label::kMovingObject) continue;
      ++moving_points;
      // The point belongs to an object assigned to this very scan.
      const Eigen::Vector3d world =
          scan.info.pose.Apply({scan.points.x[i], scan.points.y[i], scan.points.z[i]});
      bool explained = false;
      for (size_t j = 0; j < objects.size(); ++j) {
        if (survey->moving_object_scan[j] == static_cast<int>(s) &&
            ConvexDistance(objects[j].footprint.polygon, world.head<2>()) < 0.05) {
          explained = true;
        }
      }
      ASSERT_TRUE(explained) << "scan " << s << " point " << i;
    }
  }
  for (const int scan : survey->moving_object_scan) assigned += scan >= 0;
  EXPECT_GE(assigned, 4);
  EXPECT_GT(moving_points, 0);
}

TEST(SurveyTest, SameSeedSameSurveyWhateverTheThreads) {
  SurveyOptions options = WarehouseSurvey(2);
  CollectingSink two_threads, one_thread, other_seed;
  ASSERT_TRUE(SimulateSurvey(options, two_threads).ok());
  options.threads = 1;
  ASSERT_TRUE(SimulateSurvey(options, one_thread).ok());
  options.seed = 2;
  ASSERT_TRUE(SimulateSurvey(options, other_seed).ok());
  EXPECT_EQ(Hash(two_threads), Hash(one_thread));
  EXPECT_NE(Hash(two_threads), Hash(other_seed));
}

TEST(SurveyTest, StationsStandOnOpenFloorAndScansStreamInBlocks) {
  CollectingSink sink;
  SurveyOptions options = WarehouseSurvey(0);
  options.stations.spacing = 15;
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(options, sink);
  ASSERT_TRUE(survey.ok()) << survey.status();
  ASSERT_GE(survey->stations.size(), 6u);  // a 15 m grid over 60 x 40 m, a few spots blocked
  for (size_t i = 0; i < survey->stations.size(); ++i) {
    const Station& station = survey->stations[i];
    EXPECT_TRUE(survey->warehouse.IsFloorAt(station.xy.x(), station.xy.y()));
    EXPECT_NEAR(station.origin.z() - station.floor_z, 1.5, 1e-12);
    EXPECT_LE(std::abs(station.yaw), 20 * M_PI / 180);
    EXPECT_TRUE(sink.scans[i].info.origin->isApprox(station.origin));
    EXPECT_EQ(sink.scans[i].info.name, absl::StrFormat("scan_%03d", i));
  }
  // Blocks are whole columns of about 32 k rays: memory does not grow with the scan.
  EXPECT_LE(sink.largest_block, 32768u);
}

TEST(SurveyTest, MixedResolutionsCycleTheStepsOverTheStations) {
  SurveyOptions options = WarehouseSurvey(3);
  options.station_steps_mrad = {20, 40};
  CollectingSink sink;
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(options, sink);
  ASSERT_TRUE(survey.ok()) << survey.status();
  ASSERT_EQ(sink.scans.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    ScannerOptions scanner = options.scanner;
    scanner.step_mrad = i % 2 == 0 ? 20 : 40;
    const ScanGrid grid(scanner);
    EXPECT_EQ(survey->stations[i].step_mrad, scanner.step_mrad);
    EXPECT_EQ(sink.scans[i].info.columns, grid.columns()) << "scan " << i;
    EXPECT_EQ(sink.scans[i].info.rows, grid.rows()) << "scan " << i;
    for (const int32_t row : sink.scans[i].points.row) ASSERT_LT(row, grid.rows());
  }
  EXPECT_NE(sink.scans[0].info.columns, sink.scans[1].info.columns);
}

TEST(SurveyTest, MezzanineStationsStandOnTheDeck) {
  SurveyOptions options = WarehouseSurvey(2);
  options.scanner.step_mrad = 30;
  options.stations.mezzanine_count = 2;
  CollectingSink sink;
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(options, sink);
  ASSERT_TRUE(survey.ok()) << survey.status();
  ASSERT_EQ(survey->stations.size(), 4u);
  ASSERT_TRUE(survey->warehouse.mezzanine.has_value());
  const Deck& deck = *survey->warehouse.mezzanine;
  for (size_t i = 0; i < 4; ++i) {
    const Station& station = survey->stations[i];
    EXPECT_EQ(station.on_mezzanine, i >= 2) << "station " << i;
    if (!station.on_mezzanine) continue;
    EXPECT_GE(InsetDepth(deck.outline, station.xy), 1.0);
    EXPECT_NEAR(station.origin.z(), deck.top + options.scanner.tripod_height, 1e-12);
    EXPECT_NEAR(station.floor_z, survey->warehouse.FloorHeight(station.xy.x(), station.xy.y()),
                1e-12);
    // The steepest rays down meet the deck around the tripod.
    const CollectingSink::Scan& scan = sink.scans[i];
    int steep = 0, on_deck = 0;
    for (size_t p = 0; p < scan.points.size(); ++p) {
      // Below 55 degrees down.
      if (scan.points.z[p] > -1.43 * std::hypot(scan.points.x[p], scan.points.y[p])) continue;
      ++steep;
      on_deck += static_cast<Label>(scan.labels[p]) == Label::kMezzanine;
    }
    EXPECT_GT(steep, 0);
    EXPECT_GT(on_deck, 0.9 * steep);
  }
  // Without a mezzanine there is nowhere to put them.
  options.scene.mezzanine.enabled = false;
  CollectingSink none;
  EXPECT_EQ(SimulateSurvey(options, none).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(SurveyTest, ExplicitStationsMustBeOnTheFloor) {
  SurveyOptions options = WarehouseSurvey(0);
  options.stations.positions = {{-5, 10}};
  CollectingSink sink;
  EXPECT_EQ(SimulateSurvey(options, sink).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace scanforge::simulate
