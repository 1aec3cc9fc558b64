// Virtual points on a simulated warehouse survey: tiled with SurveyWriter as ingest does, then
// each station's virtual point against the simulator's true floor height under the tripod.
#include <cmath>

#include "common/store/local_store.h"
#include "common/survey/survey_reader.h"
#include "common/survey/survey_writer.h"
#include "gtest/gtest.h"
#include "services/ground/virtual_point_filter.h"
#include "services/ground/virtual_points.h"
#include "tests/testing/fake_clock.h"
#include "tests/testing/temp_dir.h"
#include "tools/simulate/survey.h"

namespace scanforge {
namespace {

// Feeds simulated scans to a SurveyWriter.
class TilingSink : public simulate::ScanSink {
 public:
  explicit TilingSink(SurveyWriter* writer) : writer_(writer) {}
  absl::Status BeginScan(const ScanInfo& scan) override { return writer_->BeginScan(scan, "sim"); }
  absl::Status Write(const PointBlock& block, absl::Span<const uint8_t>) override {
    return writer_->Add(block);
  }
  absl::Status EndScan() override { return writer_->EndScan(); }
  absl::Status Finish() override { return absl::OkStatus(); }

 private:
  SurveyWriter* writer_;
};

TEST(VirtualPointsSimulatedTest, StationFloorHeightsWithinAFewMillimetres) {
  TempDir dir;
  FakeClock clock;
  std::unique_ptr<RocksDatabase> db = *RocksDatabase::Open(dir.path() + "/db", {});
  BlobStore blobs(db.get(), &clock);
  LocalStore store(db.get(), &blobs, nullptr);
  SurveyWriter writer(&store, Fence{}, "sim", "g", SurveyWriterOptions());
  TilingSink sink(&writer);
  simulate::SurveyOptions options;
  options.scanner.step_mrad = 4;  // coarse, but thousands of returns in the band
  options.stations.count = 6;
  absl::StatusOr<simulate::SurveyResult> survey = simulate::SimulateSurvey(options, sink);
  ASSERT_TRUE(survey.ok()) << survey.status();
  absl::StatusOr<v1::SurveyRecord> record = writer.Finish("sim", 0);
  ASSERT_TRUE(record.ok());

  std::vector<VirtualPoint> points;
  for (uint32_t i = 0; i < record->scan_count(); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = [&]() -> absl::StatusOr<v1::ScanRecord> {
      absl::StatusOr<std::optional<std::string>> value =
          store.Get(Family::kScans, ScanRecordKey("sim", "g", i));
      if (!value.ok() || !value->has_value()) return absl::NotFoundError("scan");
      v1::ScanRecord parsed;
      parsed.ParseFromString(**value);
      return parsed;
    }();
    ASSERT_TRUE(scan.ok());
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
