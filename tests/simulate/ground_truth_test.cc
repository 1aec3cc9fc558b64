#include "tools/simulate/ground_truth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "tests/simulate/collecting_sink.h"
#include "tests/testing/temp_dir.h"
#include "tools/simulate/binary_point_writer.h"
#include "tools/simulate/floor_grid.h"
#include "tools/simulate/label_file.h"
#include "tools/simulate/sinks.h"

namespace scanforge::simulate {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

template <typename T>
T At(const std::string& bytes, size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

// A 24 m x 16 m hall with every floor feature, a few racks and columns, scanned coarsely.
SurveyOptions SmallSurvey() {
  SurveyOptions options;
  options.scene.hall.length = 24;
  options.scene.hall.width = 16;
  options.scene.hall.column_spacing_x = 8;
  options.scene.hall.column_spacing_y = 8;
  options.scene.floor.section_length = 6;
  options.scanner.step_mrad = 25;
  options.stations.count = 2;
  return options;
}

class GroundTruthTest : public ::testing::Test {
 protected:
  void Simulate() {
    absl::StatusOr<std::unique_ptr<LabelFileSink>> labels =
        LabelFileSink::Create(absl::StrCat(dir_.path(), "/", kLabelsFile));
    ASSERT_TRUE(labels.ok()) << labels.status();
    absl::StatusOr<std::unique_ptr<PointWriter>> writer =
        OpenBinaryPointWriter(absl::StrCat(dir_.path(), "/points.sfb"));
    ASSERT_TRUE(writer.ok()) << writer.status();
    PointWriterSink points(std::move(*writer));
    TeeSink tee({&collected_, labels->get(), &points});
    absl::StatusOr<SurveyResult> survey = SimulateSurvey(options_, tee);
    ASSERT_TRUE(survey.ok()) << survey.status();
    GroundTruthOptions ground_truth;
    ground_truth.grid_resolution = 0.05;
    ASSERT_TRUE(WriteGroundTruth(*survey, options_, ground_truth, dir_.path()).ok());
    survey_.emplace(std::move(*survey));
  }

  TempDir dir_;
  SurveyOptions options_ = SmallSurvey();
  CollectingSink collected_;
  std::optional<SurveyResult> survey_;
};

TEST_F(GroundTruthTest, LabelFileHoldsEveryPointsLabelInOrder) {
  Simulate();
  const std::string bytes = ReadFile(absl::StrCat(dir_.path(), "/", kLabelsFile));
  ASSERT_GE(bytes.size(), kLabelFileHeaderBytes);
  EXPECT_EQ(bytes.substr(0, 8), "SFLABELS");
  EXPECT_EQ(At<uint32_t>(bytes, 8), 1u);
  EXPECT_EQ(At<uint32_t>(bytes, 12), 2u);
  std::string expected;
  for (const CollectingSink::Scan& scan : collected_.scans) {
    expected.append(scan.labels.begin(), scan.labels.end());
  }
  EXPECT_EQ(At<uint64_t>(bytes, 16), expected.size());
  EXPECT_EQ(bytes.substr(kLabelFileHeaderBytes), expected);
}

TEST_F(GroundTruthTest, FloorGridIsFloorHeightWhereThereIsFloor) {
  Simulate();
  const Warehouse& warehouse = survey_->warehouse;
  const FloorGridLayout layout = LayoutFloorGrid(warehouse, 0.05);
  const std::string bytes = ReadFile(absl::StrCat(dir_.path(), "/", kFloorGridFile));
  ASSERT_EQ(bytes.size(), static_cast<size_t>(layout.rows * layout.columns) * sizeof(float));
  int64_t floor_cells = 0, empty_cells = 0;
  for (int64_t i = 0; i < layout.rows; ++i) {
    for (int64_t j = 0; j < layout.columns; ++j) {
      const float z = At<float>(bytes, sizeof(float) * static_cast<size_t>(i * layout.columns + j));
      const Eigen::Vector2d c = layout.CellCentre(i, j);
      if (warehouse.IsFloorAt(c.x(), c.y())) {
        ASSERT_NEAR(z, warehouse.FloorHeight(c.x(), c.y()), 1e-5) << i << ", " << j;
        ++floor_cells;
      } else {
        ASSERT_TRUE(std::isnan(z)) << i << ", " << j;
        ++empty_cells;
      }
    }
  }
  EXPECT_GT(floor_cells, 100000);  // ~24 x 16 m at 5 cm
  EXPECT_GT(empty_cells, 100);     // columns, uprights and the skewed walls' corners
  const std::string sidecar = ReadFile(absl::StrCat(dir_.path(), "/", kFloorGridSidecar));
  EXPECT_TRUE(absl::StrContains(sidecar, absl::StrCat("\"rows\": ", layout.rows)));
  EXPECT_TRUE(absl::StrContains(sidecar, absl::StrCat("\"columns\": ", layout.columns)));
  EXPECT_TRUE(absl::StrContains(sidecar, "\"resolution\": 0.05"));
}

TEST_F(GroundTruthTest, FloorPlanAndManifestListWhatIsThere) {
  Simulate();
  const std::string plan = ReadFile(absl::StrCat(dir_.path(), "/", kFloorPlanFile));
  for (const char* needle :
       {"\"label\": \"wall\"", "\"label\": \"column\"", "\"label\": \"rack\"",
        "\"kind\": \"column_centre\"", "\"ramp\"", "\"gutter\"", "\"bumps\""}) {
    EXPECT_TRUE(absl::StrContains(plan, needle)) << needle;
  }
  const std::string manifest = ReadFile(absl::StrCat(dir_.path(), "/", kSurveyFile));
  EXPECT_TRUE(
      absl::StrContains(manifest, absl::StrCat("\"points\": ", collected_.scans[1].points.size())));
  EXPECT_TRUE(absl::StrContains(
      manifest, absl::StrCat("\"first_point\": ", collected_.scans[0].points.size())));
  EXPECT_TRUE(absl::StrContains(manifest, "\"name\": \"moving_object\""));
}

TEST_F(GroundTruthTest, PointFileHoldsScansAndBlocks) {
  Simulate();
  const std::string bytes = ReadFile(absl::StrCat(dir_.path(), "/points.sfb"));
  ASSERT_EQ(bytes.substr(0, 8), "SFPOINTS");
  size_t offset = 16;
  int scans = 0;
  uint64_t points = 0;
  while (true) {
    const auto record = At<uint32_t>(bytes, offset);
    offset += 4;
    if (record == 3) break;
    if (record == 1) {
      const auto name_size = At<uint32_t>(bytes, offset);
      EXPECT_EQ(bytes.substr(offset + 4, name_size), absl::StrCat("scan_00", scans));
      offset += 4 + name_size + 7 * 8 + 1 + 3 * 8;
      EXPECT_EQ(At<int64_t>(bytes, offset), collected_.scans[scans].info.rows);
      offset += 2 * 8;
      EXPECT_EQ(At<uint32_t>(bytes, offset), kFieldIntensity | kFieldRowColumn);
      offset += 4;
      ++scans;
    } else {
      ASSERT_EQ(record, 2u);
      const auto n = At<uint32_t>(bytes, offset);
      offset += 4 + static_cast<size_t>(n) * (3 * 4 + 4 + 2 * 4);
      points += n;
    }
    ASSERT_LE(offset, bytes.size());
  }
  EXPECT_EQ(offset, bytes.size());
  EXPECT_EQ(scans, 2);
  EXPECT_EQ(points, collected_.scans[0].points.size() + collected_.scans[1].points.size());
}

}  // namespace
}  // namespace scanforge::simulate
