// The ground job end to end on a small simulated warehouse: every deliverable on disk, read back
// and checked against the report and the true floor; and the bad surveys the issue names (no
// origins, every virtual point rejected, no seed reachable) fail naming the stations and leave
// no files behind.
#include "services/ground/adapter/ground_job.h"

#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/formats/registry.h"
#include "common/survey/cleaning_records.h"
#include "common/survey/survey_writer.h"
#include "common/util/file.h"
#include "gtest/gtest.h"
#include "tests/testing/test_store.h"
#include "tools/evaluate/ground_quality.h"

namespace scanforge {
namespace {

namespace fs = std::filesystem;

class GroundJobTest : public ::testing::Test {
 protected:
  // A survey of level floor rings around stations at `floors` (x, y, floor z), scanned from
  // 1.5 m above each: enough for phases 1-2 and nothing else.
  // Floor rings from `inner` to 3 m around each station (its blind cone's edge is at 0.87 m).
  void WriteRings(const std::string& id, const std::vector<Eigen::Vector3d>& floors,
                  bool with_origins, double inner = 0.9) {
    SurveyWriter writer(store_, Fence{}, id, "g", SurveyWriterOptions());
    for (size_t s = 0; s < floors.size(); ++s) {
      ScanInfo info;
      info.name = absl::StrCat("station_", s);
      if (with_origins) info.origin = floors[s] + Eigen::Vector3d(0, 0, 1.5);
      ASSERT_TRUE(writer.BeginScan(info, "rings").ok());
      PointBlock block;
      for (double r = inner; r < 3; r += 0.01) {
        for (double a = 0; a < 2 * M_PI; a += 0.01) {
          block.x.push_back(floors[s].x() + r * std::cos(a));
          block.y.push_back(floors[s].y() + r * std::sin(a));
          block.z.push_back(floors[s].z());
        }
      }
      ASSERT_TRUE(writer.Add(block).ok());
      ASSERT_TRUE(writer.EndScan().ok());
    }
    absl::StatusOr<v1::SurveyRecord> record = writer.Finish(id, 0);
    ASSERT_TRUE(record.ok());
    const StoreWrite commit = SurveyWriter::Commit(*record);
    ASSERT_TRUE(store_->Write(Fence{}, {&commit, 1}).ok());
  }

  absl::Status RunOn(const std::string& id, const std::string& out) {
    absl::StatusOr<SurveyReader> survey = SurveyReader::Open(store_, id);
    if (!survey.ok()) return survey.status();
    return RunGroundJob(*survey, GroundJobOptions(), out, GroundMonitor()).status();
  }

  static bool Empty(const std::string& dir) {
    return !fs::exists(dir) || fs::directory_iterator(dir) == fs::directory_iterator();
  }

  TestStore test_store_;
  TempDir& dir_ = test_store_.dir;
  LocalStore* store_ = test_store_.store.get();
};

TEST_F(GroundJobTest, WritesEveryDeliverable) {
  simulate::SurveyOptions scene = QualityScene(16, 12, 3);
  scene.stations.spacing = 6;
  absl::StatusOr<simulate::SurveyResult> truth = SimulateIntoStore(scene, store_, "s");
  ASSERT_TRUE(truth.ok()) << truth.status();
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(store_, "s");
  ASSERT_TRUE(survey.ok());
  v1::GroundParams params;
  params.set_flatness_preset("din18202-row3");
  absl::StatusOr<GroundJobOptions> options = GroundJobOptionsFromParams(params);
  ASSERT_TRUE(options.ok());
  const std::string out = dir_.path() + "/out";
  absl::StatusOr<v1::GroundReport> report = RunGroundJob(*survey, *options, out, GroundMonitor());
  ASSERT_TRUE(report.ok()) << report.status();

  // Exactly the files the report names, and no staging left.
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(out)) names.insert(entry.path().filename());
  EXPECT_EQ(names, std::set<std::string>(report->files().begin(), report->files().end()));
  EXPECT_EQ(names.size(), 9u);
  EXPECT_EQ(report->survey_points(), survey->record().point_count());
  // Walls and ceiling hold most returns; the floor some 10 % in this hall.
  EXPECT_GT(report->ground_points(), report->survey_points() / 20);
  // Phases 1-6 (the virtual point filter inside the first), then the job's classification, gap
  // filling and maps; the floor's area and what those last two cost per 1000 m² of it.
  ASSERT_EQ(report->phases_size(), 8);
  EXPECT_EQ(report->phases(5).name(), "classify");
  EXPECT_EQ(report->phases(5).points_out(), report->ground_points());
  EXPECT_EQ(report->phases(7).name(), "maps");
  const v1::GroundGridReport& area = report->grid();
  EXPECT_NEAR(area.floor_area_m2(),
              (area.cells_measured() + area.cells_interpolated() + area.cells_filled()) *
                  area.resolution() * area.resolution(),
              1e-6);
  EXPECT_NEAR(
      area.area_seconds_per_1000_m2(),
      (report->phases(6).seconds() + report->phases(7).seconds()) / area.floor_area_m2() * 1e3,
      1e-9);
  EXPECT_EQ(report->virtual_points_size(), static_cast<int>(survey->record().scan_count()));
  // Every length left to the spacing was derived from it: the grow step reaches the rings at
  // the far edge of every station's cell (2.5 x the widest ring spacing), the voxel a tenth.
  const v1::GroundLengths& lengths = report->lengths();
  EXPECT_EQ(lengths.derived_size(), 5);
  ASSERT_EQ(lengths.scans_size(), static_cast<int>(survey->record().scan_count()));
  double widest = 0;
  for (const v1::GroundScanSpacing& scan : lengths.scans()) {
    // The simulator writes gridded scans: 2π / columns = its 3 mrad step (rounded to close the
    // circle), the tripod 1.5 m over the floor; each reaches past halfway to its nearest
    // neighbour (its cell's edge) and no farther than the survey's farthest corner.
    EXPECT_TRUE(scan.step_from_grid());
    EXPECT_NEAR(scan.step_mrad(), 3, 0.01);
    EXPECT_NEAR(scan.scanner_height_m(), 1.5, 0.02);
    double nearest = 1e9;
    const v1::ScanRecord self = *survey->Scan(scan.scan());
    for (uint32_t j = 0; j < survey->record().scan_count(); ++j) {
      const v1::ScanRecord other = *survey->Scan(j);
      const double d = std::hypot(self.origin().x() - other.origin().x(),
                                  self.origin().y() - other.origin().y());
      if (j != scan.scan()) nearest = std::min(nearest, d);
    }
    EXPECT_GE(scan.reach_m(), 0.5 * nearest);
    const v1::BoundingBox& box = survey->record().bounds();
    const double corner =
        std::hypot(std::max(self.origin().x() - box.min().x(), box.max().x() - self.origin().x()),
                   std::max(self.origin().y() - box.min().y(), box.max().y() - self.origin().y()));
    EXPECT_LE(scan.reach_m(), corner);
    const double h = scan.scanner_height_m(), rho = scan.reach_m();
    EXPECT_NEAR(scan.ring_spacing_m(), (rho * rho + h * h) * scan.step_mrad() * 1e-3 / h, 1e-9);
    widest = std::max(widest, scan.ring_spacing_m());
  }
  // The ring length: the normal radius and the voxel follow it, the grow step too but never
  // below 0.25 m (the shadows of small things on the floor).
  const double ring_length = std::clamp(2.5 * widest, 0.05, 0.35);
  EXPECT_NEAR(lengths.grow_radius(), std::max(ring_length, 0.25), 1e-9);
  // Past 0.35 m the step grows far from the stations, up to 0.7 m.
  EXPECT_NEAR(lengths.sparse_grow_radius(), 2.5 * widest > 0.35 ? std::min(2.5 * widest, 0.7) : 0,
              1e-9);
  EXPECT_EQ(lengths.normal_radius(), std::min(ring_length, 0.1));
  EXPECT_NEAR(lengths.voxel_size(), std::clamp(ring_length / 10, 0.005, 0.025), 0.0005);

  // The report on disk is the report returned.
  v1::GroundReport parsed;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(
                  *ReadFileToString(out + "/ground.json", "report"), &parsed)
                  .ok());
  EXPECT_EQ(parsed.ground_points(), report->ground_points());
  EXPECT_EQ(parsed.flatness_table(), "DIN 18202 Table 3 row 3");
  EXPECT_GT(parsed.flatness_size(), 0);

  // Classified LAS: every survey point, class 2 exactly as many as the report's ground points.
  uint64_t las_points = 0, las_ground = 0;
  {
    absl::StatusOr<std::unique_ptr<PointReader>> las = OpenPointReader(out + "/classified.las");
    ASSERT_TRUE(las.ok()) << las.status();
    ASSERT_TRUE((*las)->NextScan().ok());
    PointBlock block;
    while (true) {
      absl::StatusOr<size_t> read = (*las)->Read(1 << 16, &block);
      ASSERT_TRUE(read.ok()) << read.status();
      if (*read == 0) break;
      ASSERT_TRUE(block.has(kFieldClassification));
      for (uint8_t c : block.classification) {
        ASSERT_TRUE(c == 1 || c == 2);
        las_ground += c == 2;
      }
      las_points += block.size();
    }
  }
  EXPECT_EQ(las_points, report->survey_points());
  EXPECT_EQ(las_ground, report->ground_points());
  // The points carry no GPS time: format 0 or 2 (with colour), and nothing more a point.
  {
    const std::string las = *ReadFileToString(out + "/classified.las", "las");
    ASSERT_GT(las.size(), 107u);
    uint32_t point_offset;
    uint16_t record_length;
    std::memcpy(&point_offset, las.data() + 96, sizeof(point_offset));
    std::memcpy(&record_length, las.data() + 105, sizeof(record_length));
    const int point_format = static_cast<uint8_t>(las[104]);
    EXPECT_TRUE(point_format == 0 || point_format == 2) << point_format;
    EXPECT_EQ(record_length, point_format == 2 ? 26 : 20);
    EXPECT_EQ(las.size(), point_offset + las_points * record_length);
  }

  // Ground E57: the ground points, coloured cool (low) to warm (high).
  {
    absl::StatusOr<std::unique_ptr<PointReader>> e57 = OpenPointReader(out + "/ground.e57");
    ASSERT_TRUE(e57.ok()) << e57.status();
    ASSERT_TRUE((*e57)->NextScan().ok());
    PointBlock block;
    uint64_t points = 0;
    double low_z = 1e9, high_z = -1e9;
    std::array<uint8_t, 3> low_rgb{}, high_rgb{};
    while (*(*e57)->Read(1 << 16, &block) > 0) {
      ASSERT_TRUE(block.has(kFieldColor));
      for (size_t i = 0; i < block.size(); ++i) {
        if (block.z[i] < low_z)
          low_z = block.z[i], low_rgb = {block.red[i], block.green[i], block.blue[i]};
        if (block.z[i] > high_z)
          high_z = block.z[i], high_rgb = {block.red[i], block.green[i], block.blue[i]};
      }
      points += block.size();
    }
    EXPECT_EQ(points, report->ground_points());
    EXPECT_GT(low_rgb[2], low_rgb[0]);    // blue
    EXPECT_GT(high_rgb[0], high_rgb[2]);  // red
  }

  // The float32 grid: as large as its frame says, measured cells on the true floor.
  const v1::GroundGridReport& grid = report->grid();
  absl::StatusOr<std::string> raster = ReadFileToString(out + "/height_grid.f32", "grid");
  ASSERT_TRUE(raster.ok());
  ASSERT_EQ(raster->size(), static_cast<size_t>(grid.width()) * grid.height() * sizeof(float));
  const float* z = reinterpret_cast<const float*>(raster->data());
  int checked = 0, close = 0;
  double error_sum = 0;
  // Samples some 25 × 20 cm apart, whatever the derived cell.
  const int row_step = std::max(1, static_cast<int>(std::lround(0.25 / grid.resolution())));
  const int col_step = std::max(1, static_cast<int>(std::lround(0.2 / grid.resolution())));
  for (int row = 0; row < grid.height(); row += row_step) {
    for (int col = 0; col < grid.width(); col += col_step) {
      const float value = z[static_cast<size_t>(row) * grid.width() + col];
      const double x = grid.origin_x() + (col + 0.5) * grid.resolution();
      const double y = grid.origin_y() + (row + 0.5) * grid.resolution();
      if (std::isnan(value) || !truth->warehouse.IsFloorAt(x, y)) continue;
      ++checked;
      const double error = std::abs(value - truth->warehouse.FloorHeight(x, y));
      close += error < 0.003;
      error_sum += error;
    }
  }
  EXPECT_GT(checked, 1000);
  // The ground bar: mean error at most 3 mm over the measured and interpolated cells. The cells
  // beyond 3 mm lie where a grid cell straddles the gutter and the joints: the derived cell is
  // 2.5 cm here (the stations' cells reach 8.5 m to the hall's empty east corners): 94 % of
  // the cells within 3 mm (at 1.5 cm, 98 %).
  EXPECT_LE(error_sum / checked, 0.003);
  EXPECT_GT(close, checked * 93 / 100)
      << "cell " << grid.resolution() << " m, mean error " << error_sum / checked;
  const std::string meta = *ReadFileToString(out + "/height_grid.json", "meta");
  EXPECT_NE(meta.find(absl::StrCat("\"resolution\": ", grid.resolution(), ",")), std::string::npos)
      << meta;
  EXPECT_NE(meta.find("\"file\": \"height_grid_provenance.u8\""), std::string::npos) << meta;
  EXPECT_NE(meta.find("\"2\": \"interpolated"), std::string::npos) << meta;

  // The provenance raster: a byte a cell, no data exactly where the grid is NaN, counted as the
  // report counts.
  absl::StatusOr<std::string> provenance =
      ReadFileToString(out + "/height_grid_provenance.u8", "provenance");
  ASSERT_TRUE(provenance.ok());
  ASSERT_EQ(provenance->size(), static_cast<size_t>(grid.width()) * grid.height());
  int64_t codes[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < provenance->size(); ++i) {
    const uint8_t code = static_cast<uint8_t>((*provenance)[i]);
    ASSERT_LE(code, 3) << i;
    ASSERT_EQ(code == 0, std::isnan(z[i])) << i;
    ++codes[code];
  }
  EXPECT_EQ(codes[0], grid.cells_empty());
  EXPECT_EQ(codes[1], grid.cells_measured());
  EXPECT_EQ(codes[2], grid.cells_interpolated());
  EXPECT_EQ(codes[3], grid.cells_filled());
  EXPECT_GT(codes[1], 0);
  EXPECT_GT(codes[2], 0);

  // The maps decode, at the size the layout plans.
  MapLayout layout = PlanMapLayout(
      GridFrame{grid.origin_x(), grid.origin_y(), grid.resolution(), grid.width(), grid.height()},
      options->render);
  for (const char* name : {"height_map.png", "deviation_map.png", "ground_analysis.png"}) {
    cv::Mat image = cv::imread(out + "/" + name, cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty()) << name;
    EXPECT_EQ(image.cols, layout.image_width_px) << name;
    EXPECT_EQ(image.rows, layout.image_height_px) << name;
  }
}

// A sparse survey (10 mrad: floor points on rings 10-50 cm apart beyond ~8 m, an unmeasured disk
// under each station): the filled grid covers the floor between the rings, not the rings alone.
// What the region grow does not reach (here 75 % of the level points: its 5 cm step does not
// bridge such rings) stays no data, gaps wider than max_gap_width_m that run to the border.
TEST_F(GroundJobTest, SparseSurveyGridIsFilledBetweenTheRings) {
  simulate::SurveyOptions scene = QualityScene(16, 12, 10);
  scene.stations.spacing = 6;
  absl::StatusOr<simulate::SurveyResult> truth = SimulateIntoStore(scene, store_, "sparse");
  ASSERT_TRUE(truth.ok()) << truth.status();
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(store_, "sparse");
  ASSERT_TRUE(survey.ok());
  const std::string out = dir_.path() + "/out";
  absl::StatusOr<v1::GroundReport> report =
      RunGroundJob(*survey, GroundJobOptions(), out, GroundMonitor());
  ASSERT_TRUE(report.ok()) << report.status();
  const v1::GroundGridReport& grid = report->grid();
  const std::string raster = *ReadFileToString(out + "/height_grid.f32", "grid");
  const std::string provenance = *ReadFileToString(out + "/height_grid_provenance.u8", "codes");
  ASSERT_EQ(provenance.size(), static_cast<size_t>(grid.width()) * grid.height());
  const float* z = reinterpret_cast<const float*>(raster.data());
  int64_t floor = 0, covered = 0, measured = 0, close = 0;
  for (int row = 0; row < grid.height(); row += 3) {
    for (int col = 0; col < grid.width(); col += 3) {
      const size_t i = static_cast<size_t>(row) * grid.width() + col;
      const double x = grid.origin_x() + (col + 0.5) * grid.resolution();
      const double y = grid.origin_y() + (row + 0.5) * grid.resolution();
      if (!truth->warehouse.IsFloorAt(x, y)) continue;
      ++floor;
      measured += provenance[i] == 1;
      if (std::isnan(z[i])) continue;
      ++covered;
      close += std::abs(z[i] - truth->warehouse.FloorHeight(x, y)) < 0.003;
    }
  }
  std::printf(
      "sparse: %lld floor cells sampled, %.1f %% measured, %.1f %% with a height, %.1f %% "
      "of those within 3 mm\n",
      static_cast<long long>(floor), 100.0 * measured / floor, 100.0 * covered / floor,
      100.0 * close / covered);
  // On this scene: 3.8 % measured, 32 % with a height: the fill, not the scan, gives most of it.
  EXPECT_LT(measured, floor / 10);
  EXPECT_GT(covered, 5 * measured);
  EXPECT_GT(close, covered * 98 / 100);
}

TEST_F(GroundJobTest, SurveyWithoutOriginsFailsAndWritesNothing) {
  WriteRings("blind", {{0, 0, 0}, {5, 0, 0}}, false);
  const std::string out = dir_.path() + "/out";
  absl::Status status = RunOn("blind", out);
  EXPECT_EQ(status.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(status.message().find("no scanner origins"), std::string::npos) << status;
  EXPECT_TRUE(Empty(out));
}

TEST_F(GroundJobTest, EveryVirtualPointRejectedNamesTheStations) {
  // Two stations 5 m apart whose floors differ by 0.5 m: a 10 % slope, inconsistent.
  WriteRings("steep", {{0, 0, 0}, {5, 0, 0.5}}, true);
  const std::string out = dir_.path() + "/out";
  absl::Status status = RunOn("steep", out);
  EXPECT_EQ(status.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(status.message().find("no virtual point on the floor survived"), std::string::npos)
      << status;
  EXPECT_NE(status.message().find("station_0"), std::string::npos) << status;
  EXPECT_NE(status.message().find("station_1"), std::string::npos) << status;
  EXPECT_TRUE(Empty(out));
}

TEST_F(GroundJobTest, NoSeedReachableNamesTheStation) {
  // One station whose floor starts 1.5 m out: past its blind cone's edge plus a grow step
  // (at most 35 cm), so no candidate is near enough to seed it.
  WriteRings("alone", {{0, 0, 0}}, true, /*inner=*/1.5);
  const std::string out = dir_.path() + "/out";
  absl::Status status = RunOn("alone", out);
  EXPECT_EQ(status.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(status.message().find("no seed reachable"), std::string::npos) << status;
  EXPECT_NE(status.message().find("station_0"), std::string::npos) << status;
  EXPECT_TRUE(Empty(out));
}

// A REMOVE cleaning of `id` over the square |x - x0|, |y| <= half, as version `version`.
void CleanSquare(Store& store, const std::string& id, int64_t version, double x0, double half) {
  v1::CleaningRecord record;
  record.set_id(absl::StrCat("c", version));
  record.set_version(version);
  for (auto [x, y] : {std::pair{-half, -half}, {half, -half}, {half, half}, {-half, half}}) {
    v1::Point2* p = record.add_polygon();
    p->set_x(x0 + x);
    p->set_y(y);
  }
  ASSERT_TRUE(ValidateCleaningRegion(record).ok());
  const StoreWrite write = CleaningWrite(id, record);
  ASSERT_TRUE(store.Write(Fence{}, {&write, 1}).ok());
}

struct LasCount {
  uint64_t points = 0, ground = 0, in_square = 0;
};

LasCount CountClassified(const std::string& path) {
  LasCount count;
  absl::StatusOr<std::unique_ptr<PointReader>> las = OpenPointReader(path);
  EXPECT_TRUE(las.ok()) << las.status();
  if (!las.ok() || !(*las)->NextScan().ok()) return count;
  PointBlock block;
  while (true) {
    absl::StatusOr<size_t> read = (*las)->Read(1 << 16, &block);
    if (!read.ok() || *read == 0) break;
    for (size_t i = 0; i < block.size(); ++i) {
      count.points++;
      count.ground += block.classification[i] == 2;
      // 1 mm inside the square's edges: LAS coordinates are rounded.
      count.in_square += std::abs(block.x[i] - 2) < 0.499 && std::abs(block.y[i]) < 0.499;
    }
  }
  return count;
}

TEST_F(GroundJobTest, CleanedPointsAreNotPartOfTheGround) {
  WriteRings("cleaned", {{0, 0, 0}}, true);
  const std::string before = dir_.path() + "/before";
  ASSERT_TRUE(RunOn("cleaned", before).ok());
  const LasCount all = CountClassified(before + "/classified.las");
  ASSERT_GT(all.in_square, 1000u);

  // A square of floor cleaned away: the ground job reads the survey without it.
  CleanSquare(*store_, "cleaned", 1, 2, 0.5);
  const std::string after = dir_.path() + "/after";
  ASSERT_TRUE(RunOn("cleaned", after).ok());
  const LasCount cleaned = CountClassified(after + "/classified.las");
  EXPECT_EQ(cleaned.in_square, 0u);
  // Every point the survey yields now, and only those, is classified.
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(store_, "cleaned");
  ASSERT_TRUE(survey.ok());
  uint64_t yielded = 0;
  ASSERT_TRUE(survey
                  ->ReadScan(0,
                             [&](const PointBlock& points) {
                               yielded += points.size();
                               return absl::OkStatus();
                             })
                  .ok());
  EXPECT_EQ(cleaned.points, yielded);
  EXPECT_LE(cleaned.points, all.points - all.in_square);
  EXPECT_LT(cleaned.ground, all.ground);

  // The floor near the station cleaned away (out to 1.5 m in every direction) leaves no seed.
  CleanSquare(*store_, "cleaned", 2, 0, 1.5);
  const std::string none = dir_.path() + "/none";
  absl::Status status = RunOn("cleaned", none);
  EXPECT_EQ(status.code(), absl::StatusCode::kFailedPrecondition) << status;
  EXPECT_NE(status.message().find("no seed reachable"), std::string::npos) << status;
}

TEST(GroundJobOptionsTest, ParamsDefaultAndValidate) {
  absl::StatusOr<GroundJobOptions> defaults = GroundJobOptionsFromParams(v1::GroundParams());
  ASSERT_TRUE(defaults.ok());
  EXPECT_EQ(defaults->segmentation.max_slope(), 0.02);
  EXPECT_EQ(defaults->segmentation.voxel_size, 0.005);
  EXPECT_EQ(defaults->segmentation.normal_radius, 0.05);
  EXPECT_EQ(defaults->segmentation.normal_nu, 5);
  EXPECT_EQ(defaults->segmentation.grow_radius, 0.05);
  EXPECT_EQ(defaults->segmentation.grid_resolution, 0.01);
  EXPECT_EQ(defaults->regions.tolerance_m, 0.003);
  EXPECT_FALSE(defaults->flatness_limits.has_value());
  v1::GroundParams bad;
  bad.set_beta(2);
  EXPECT_EQ(GroundJobOptionsFromParams(bad).status().code(), absl::StatusCode::kInvalidArgument);
  v1::GroundParams lanes_without_table;
  lanes_without_table.set_lanes("lane,x,y\nA,0,0\nA,5,0\n");
  EXPECT_NE(GroundJobOptionsFromParams(lanes_without_table).status().message().find("lanes"),
            std::string::npos);
  EXPECT_EQ(defaults->fill.gaps.max_gap_width_m, 2);
  v1::GroundParams width;
  width.set_max_gap_width_m(-0.5);
  EXPECT_NE(GroundJobOptionsFromParams(width).status().message().find("max_gap_width_m"),
            std::string::npos);
  width.set_max_gap_width_m(0.5);
  EXPECT_EQ(GroundJobOptionsFromParams(width)->fill.gaps.max_gap_width_m, 0.5);
  v1::GroundParams preset;
  preset.set_flatness_preset("din18202-row9");
  EXPECT_EQ(GroundJobOptionsFromParams(preset).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace scanforge
