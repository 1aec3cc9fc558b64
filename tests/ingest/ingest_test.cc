// Ingest on real files written by our writers: every format in, tiles out, points back equal.
#include "services/ingest/ingest.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/formats/registry.h"
#include "common/store/local_store.h"
#include "common/survey/survey_reader.h"
#include "gtest/gtest.h"
#include "tests/testing/fake_clock.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

// A station's scan: a 2 m x 2 m patch of floor 1.5 m below the scanner plus a wall, in the
// scan frame, gridded.
PointBlock StationPoints(int n) {
  PointBlock block;
  block.Reset(kFieldIntensity | kFieldRowColumn);
  for (int i = 0; i < n; ++i) {
    const int row = i % 100, column = i / 100;
    const bool wall = i % 5 == 0;
    block.x.push_back(wall ? 4.0 : -1.0 + 0.02 * row);
    block.y.push_back(-1.0 + 0.02 * (column % 100));
    block.z.push_back(wall ? 0.01 * row : -1.5);
    block.intensity.push_back(static_cast<float>(i % 256) / 255.f);
    block.row.push_back(row);
    block.column.push_back(column);
  }
  return block;
}

ScanInfo Station(int index) {
  ScanInfo info;
  info.name = "station " + std::to_string(index);
  info.pose.translation = Eigen::Vector3d(12.0 * index, 3.0, 1.5);
  info.pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * index, Eigen::Vector3d::UnitZ()));
  info.origin = info.pose.translation;
  info.fields = kFieldIntensity | kFieldRowColumn;
  info.rows = 100;
  info.columns = 50;
  return info;
}

class IngestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = *RocksDatabase::Open(dir_.path() + "/db", RocksDatabaseOptions());
    blobs_ = std::make_unique<BlobStore>(db_.get(), &clock_);
    store_ = std::make_unique<LocalStore>(db_.get(), blobs_.get(), nullptr);
  }

  std::string WriteFile(const std::string& name, int scans, int points) {
    const std::string path = dir_.path() + "/" + name;
    absl::StatusOr<std::unique_ptr<PointWriter>> writer =
        OpenPointWriter(path, *FormatOfPath(path));
    EXPECT_TRUE(writer.ok()) << writer.status();
    for (int s = 0; s < scans; ++s) {
      EXPECT_TRUE((*writer)->BeginScan(Station(s)).ok());
      EXPECT_TRUE((*writer)->Write(StationPoints(points)).ok());
    }
    EXPECT_TRUE((*writer)->Finish().ok());
    return path;
  }

  absl::StatusOr<IngestOutcome> Ingest(const std::vector<std::string>& paths,
                                       const IngestOptions& options = IngestOptions()) {
    std::vector<IngestInput> inputs;
    for (const std::string& path : paths) inputs.push_back({path, path});
    absl::StatusOr<IngestOutcome> outcome =
        IngestFiles(store_.get(), Fence{}, "s1", "g" + std::to_string(++generation_), inputs,
                    options, IngestMonitor());
    if (outcome.ok()) {
      StoreWrite commit{Family::kSurveys, "s1", outcome->survey.SerializeAsString(), false};
      EXPECT_TRUE(store_->Write(Fence{}, {&commit, 1}).ok());
    }
    return outcome;
  }

  // Every stored point, in world coordinates, sorted.
  std::vector<std::array<double, 3>> StoredPoints() {
    absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_.get(), "s1");
    EXPECT_TRUE(reader.ok());
    std::vector<std::array<double, 3>> points;
    for (const v1::TileSummary& tile : reader->record().tiles()) {
      EXPECT_TRUE(reader
                      ->ReadTile(TileCoord{tile.tx(), tile.ty()},
                                 [&](uint32_t, const PointBlock& block) {
                                   for (size_t i = 0; i < block.size(); ++i) {
                                     points.push_back({block.x[i], block.y[i], block.z[i]});
                                   }
                                   return absl::OkStatus();
                                 })
                      .ok());
    }
    std::sort(points.begin(), points.end());
    return points;
  }

  TempDir dir_;
  FakeClock clock_;
  std::unique_ptr<RocksDatabase> db_;
  std::unique_ptr<BlobStore> blobs_;
  std::unique_ptr<LocalStore> store_;
  int generation_ = 0;
};

// Each format in, the same world points out (within what the format keeps).
TEST_F(IngestTest, EveryFormatTilesToTheSameWorldPoints) {
  std::vector<std::array<double, 3>> expected;
  for (int s = 0; s < 2; ++s) {
    const ScanInfo info = Station(s);
    const PointBlock block = StationPoints(5000);
    for (size_t i = 0; i < block.size(); ++i) {
      const Eigen::Vector3d p = info.pose.Apply({block.x[i], block.y[i], block.z[i]});
      expected.push_back({p.x(), p.y(), p.z()});
    }
  }
  std::sort(expected.begin(), expected.end());
  for (const char* name :
       {"survey.e57", "survey.ptx", "survey.las", "survey.ply", "survey.pcd", "survey.xyz"}) {
    SCOPED_TRACE(name);
    const std::string path = WriteFile(name, 2, 5000);
    absl::StatusOr<IngestOutcome> outcome = Ingest({path});
    ASSERT_TRUE(outcome.ok()) << outcome.status();
    EXPECT_EQ(outcome->report.point_count(), 10000u);
    std::vector<std::array<double, 3>> stored = StoredPoints();
    ASSERT_EQ(stored.size(), expected.size());
    double worst = 0;
    for (size_t i = 0; i < stored.size(); ++i) {
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(stored[i][k] - expected[i][k]));
    }
    EXPECT_LT(worst, 2e-3) << "largest coordinate difference";
  }
}

TEST_F(IngestTest, PosedFormatsKeepScansAndOriginsOthersTakeThemFromASidecar) {
  absl::StatusOr<IngestOutcome> e57 = Ingest({WriteFile("a.e57", 3, 1000)});
  ASSERT_TRUE(e57.ok()) << e57.status();
  EXPECT_EQ(e57->survey.scan_count(), 3u);
  EXPECT_TRUE(e57->survey.has_origins());
  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_.get(), "s1");
  absl::StatusOr<v1::ScanRecord> scan = reader->Scan(2);
  ASSERT_TRUE(scan.ok());
  EXPECT_NEAR(scan->origin().x(), 24.0, 1e-6);
  EXPECT_GT(scan->near_heights().bands_size(), 0) << "no near-station histogram";

  const std::string las = WriteFile("station7.las", 1, 1000);
  absl::StatusOr<IngestOutcome> bare = Ingest({las});
  ASSERT_TRUE(bare.ok());
  EXPECT_FALSE(bare->survey.has_origins());
  ASSERT_GT(bare->report.warnings_size(), 0);
  EXPECT_NE(bare->report.warnings(0).find("no scanner position"), std::string::npos);

  IngestOptions options;
  options.origins["station7"] = Eigen::Vector3d(1, 2, 3);
  absl::StatusOr<IngestOutcome> with_origins = Ingest({las}, options);
  ASSERT_TRUE(with_origins.ok());
  EXPECT_TRUE(with_origins->survey.has_origins());
}

TEST_F(IngestTest, ABadFileFailsWithItsLocationAndLeavesNoSurvey) {
  const std::string good = WriteFile("good.ptx", 1, 1000);
  const std::string bad = dir_.path() + "/bad.las";
  std::ofstream(bad) << "LASF but not really a LAS file";
  absl::StatusOr<IngestOutcome> outcome = Ingest({good, bad});
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.status().message().find("bad.las"), absl::string_view::npos)
      << outcome.status();
  EXPECT_FALSE(store_->Get(Family::kSurveys, "s1")->has_value());
  EXPECT_EQ(Ingest({dir_.path() + "/missing.e57"}).status().code(), absl::StatusCode::kNotFound);
}

TEST_F(IngestTest, SurveyIdsFollowTheContent) {
  IngestOptions options;
  EXPECT_EQ(SurveyIdFor({"abc", "def"}, options), SurveyIdFor({"abc", "def"}, options));
  EXPECT_NE(SurveyIdFor({"abc", "def"}, options), SurveyIdFor({"abc", "deg"}, options));
  IngestOptions coarse;
  coarse.tiling.tile_size = 20;
  EXPECT_NE(SurveyIdFor({"abc"}, options), SurveyIdFor({"abc"}, coarse));
}

TEST(OriginsTest, ParsesCsvAndJsonWithLocatedErrors) {
  absl::StatusOr<OriginTable> csv =
      ParseOrigins("name,x,y,z\n# comment\nst1, 1.5, 2, 3\nst2;4;5;6\n", "stations.csv");
  ASSERT_TRUE(csv.ok()) << csv.status();
  EXPECT_EQ(csv->size(), 2u);
  EXPECT_EQ(csv->at("st2"), Eigen::Vector3d(4, 5, 6));
  absl::StatusOr<OriginTable> json = ParseOrigins(R"({"st1": [1, 2, 3]})", "stations.json");
  ASSERT_TRUE(json.ok());
  EXPECT_EQ(json->at("st1"), Eigen::Vector3d(1, 2, 3));
  absl::Status bad = ParseOrigins("st1,1,2,3\nst2,1,x,3\n", "s.csv").status();
  EXPECT_NE(bad.message().find("s.csv:2"), absl::string_view::npos) << bad;
  EXPECT_FALSE(ParseOrigins(R"({"st1": [1, 2]})", "s.json").ok());
  EXPECT_FALSE(ParseOrigins("", "empty.csv").ok());
}

}  // namespace
}  // namespace scanforge
