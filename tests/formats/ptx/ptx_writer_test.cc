#include "common/formats/ptx/ptx_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/formats/ptx/ptx_reader.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

struct Scan {
  ScanInfo info;
  PointBlock points;
};

absl::StatusOr<std::vector<Scan>> ReadFile(const std::string& path) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return source.status();
  absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenPtxReader(std::move(*source));
  if (!reader.ok()) return reader.status();
  std::vector<Scan> scans;
  while (true) {
    absl::StatusOr<std::optional<ScanInfo>> info = (*reader)->NextScan();
    if (!info.ok()) return info.status();
    if (!*info) return scans;
    // One block per scan keeps the comparison simple; the reader's blocking is tested elsewhere.
    scans.push_back({**info, {}});
    PointBlock block;
    absl::StatusOr<size_t> n = (*reader)->Read(1 << 20, &scans.back().points);
    if (!n.ok()) return n.status();
    n = (*reader)->Read(1 << 20, &block);
    if (!n.ok()) return n.status();
    EXPECT_EQ(*n, 0u);
  }
}

Pose RandomPose(std::mt19937* random) {
  std::uniform_real_distribution<double> unit(-1, 1);
  Pose pose;
  pose.rotation =
      Eigen::Quaterniond(unit(*random), unit(*random), unit(*random), unit(*random)).normalized();
  pose.translation = Eigen::Vector3d(unit(*random), unit(*random), unit(*random)) * 1000;
  return pose;
}

// A gridded scan with about a tenth of its cells empty, in PTX order.
Scan GriddedScan(std::mt19937* random, int rows, int columns, bool color) {
  Scan scan;
  scan.info.name = "grid";
  scan.info.pose = RandomPose(random);
  scan.info.origin = scan.info.pose.translation;
  scan.info.rows = rows;
  scan.info.columns = columns;
  scan.info.fields = kFieldIntensity | kFieldRowColumn | (color ? kFieldColor : 0u);
  PointBlock& p = scan.points;
  p.Reset(scan.info.fields);
  std::uniform_real_distribution<double> coordinate(-80, 80);
  std::uniform_real_distribution<float> level(0, 1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int column = 0; column < columns; ++column) {
    for (int row = 0; row < rows; ++row) {
      if ((*random)() % 10 == 0) continue;
      p.x.push_back(coordinate(*random));
      p.y.push_back(coordinate(*random));
      p.z.push_back(coordinate(*random));
      p.intensity.push_back(level(*random));
      p.row.push_back(row);
      p.column.push_back(column);
      if (color) {
        p.red.push_back(static_cast<uint8_t>(byte(*random)));
        p.green.push_back(static_cast<uint8_t>(byte(*random)));
        p.blue.push_back(static_cast<uint8_t>(byte(*random)));
      }
    }
  }
  return scan;
}

absl::Status WriteScans(const std::string& path, const std::vector<Scan>& scans,
                        size_t block_size = 100) {
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPtxWriter(path);
  if (!writer.ok()) return writer.status();
  for (const Scan& scan : scans) {
    if (absl::Status s = (*writer)->BeginScan(scan.info); !s.ok()) return s;
    // Blocks of `block_size` points, cut from the scan.
    for (size_t begin = 0; begin < scan.points.size(); begin += block_size) {
      const size_t end = std::min(scan.points.size(), begin + block_size);
      const PointBlock& all = scan.points;
      PointBlock block;
      block.Reset(all.fields);
      auto cut = [&](const auto& from, auto& to) {
        if (!from.empty()) to.assign(from.begin() + begin, from.begin() + end);
      };
      cut(all.x, block.x);
      cut(all.y, block.y);
      cut(all.z, block.z);
      cut(all.intensity, block.intensity);
      cut(all.red, block.red);
      cut(all.green, block.green);
      cut(all.blue, block.blue);
      cut(all.row, block.row);
      cut(all.column, block.column);
      if (absl::Status s = (*writer)->Write(block); !s.ok()) return s;
    }
  }
  return (*writer)->Finish();
}

void ExpectSamePoints(const PointBlock& expected, const PointBlock& actual) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    // 4 decimals: within half of 0.1 mm.
    EXPECT_NEAR(actual.x[i], expected.x[i], 0.5e-4 + 1e-12) << i;
    EXPECT_NEAR(actual.y[i], expected.y[i], 0.5e-4 + 1e-12) << i;
    EXPECT_NEAR(actual.z[i], expected.z[i], 0.5e-4 + 1e-12) << i;
    if (expected.has(kFieldIntensity)) {
      EXPECT_NEAR(actual.intensity[i], expected.intensity[i], 0.5e-5 + 1e-7) << i;
    }
    if (expected.has(kFieldRowColumn)) {
      EXPECT_EQ(actual.row[i], expected.row[i]) << i;
      EXPECT_EQ(actual.column[i], expected.column[i]) << i;
    }
    if (expected.has(kFieldColor)) {
      EXPECT_EQ(actual.red[i], expected.red[i]) << i;
      EXPECT_EQ(actual.green[i], expected.green[i]) << i;
      EXPECT_EQ(actual.blue[i], expected.blue[i]) << i;
    }
  }
}

void ExpectSamePose(const Pose& expected, const Pose& actual) {
  EXPECT_LT(expected.rotation.angularDistance(actual.rotation), 1e-12);
  EXPECT_LT((expected.translation - actual.translation).norm(), 1e-9);
}

TEST(PtxWriterTest, GriddedScansWithPosesAndPlaceholdersRoundTrip) {
  TempDir dir;
  const std::string path = dir.path() + "/scans.ptx";
  std::mt19937 random(7);
  const std::vector<Scan> scans = {GriddedScan(&random, 13, 17, false),
                                   GriddedScan(&random, 9, 5, true),
                                   GriddedScan(&random, 1, 40, false)};
  ASSERT_TRUE(WriteScans(path, scans).ok());
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));

  absl::StatusOr<std::vector<Scan>> read = ReadFile(path);
  ASSERT_TRUE(read.ok()) << read.status();
  ASSERT_EQ(read->size(), scans.size());
  for (size_t s = 0; s < scans.size(); ++s) {
    SCOPED_TRACE(s);
    const ScanInfo& info = (*read)[s].info;
    EXPECT_EQ(info.rows, scans[s].info.rows);
    EXPECT_EQ(info.columns, scans[s].info.columns);
    EXPECT_EQ(info.fields, scans[s].info.fields);
    ExpectSamePose(scans[s].info.pose, info.pose);
    ASSERT_TRUE(info.origin.has_value());
    EXPECT_LT((*info.origin - scans[s].info.pose.translation).norm(), 1e-9);
    ExpectSamePoints(scans[s].points, (*read)[s].points);
  }

  // What was read writes back to the same file: the grid, placeholders and header included.
  const std::string again = dir.path() + "/again.ptx";
  ASSERT_TRUE(WriteScans(again, *read, 1000).ok());
  absl::StatusOr<std::vector<Scan>> reread = ReadFile(again);
  ASSERT_TRUE(reread.ok()) << reread.status();
  for (size_t s = 0; s < scans.size(); ++s) {
    ExpectSamePoints((*read)[s].points, (*reread)[s].points);
  }
}

TEST(PtxWriterTest, UngriddedScanIsOneRowAndDefaultsIntensity) {
  TempDir dir;
  const std::string path = dir.path() + "/list.ptx";
  std::mt19937 random(11);
  Scan list;
  list.info.name = "list";
  list.info.pose = RandomPose(&random);
  list.points.Reset(0);  // no intensity: written as 0.5
  for (int i = 0; i < 250; ++i) {
    list.points.x.push_back(i * 0.01 + 0.001);
    list.points.y.push_back(-i * 0.02);
    list.points.z.push_back(3.5);
  }
  Scan empty;
  empty.info.name = "empty";
  empty.info.pose = RandomPose(&random);
  ASSERT_TRUE(WriteScans(path, {list, empty}).ok());
  EXPECT_FALSE(std::filesystem::exists(path + ".partial.spool"));

  absl::StatusOr<std::vector<Scan>> read = ReadFile(path);
  ASSERT_TRUE(read.ok()) << read.status();
  ASSERT_EQ(read->size(), 2u);
  EXPECT_EQ((*read)[0].info.rows, 1);
  EXPECT_EQ((*read)[0].info.columns, 250);
  ExpectSamePose(list.info.pose, (*read)[0].info.pose);
  ExpectSamePoints(list.points, (*read)[0].points);
  for (float level : (*read)[0].points.intensity) EXPECT_EQ(level, 0.5f);
  for (size_t i = 0; i < 250; ++i) EXPECT_EQ((*read)[0].points.column[i], static_cast<int>(i));
  // An empty scan keeps its place and pose as a single placeholder.
  EXPECT_EQ((*read)[1].points.size(), 0u);
  ExpectSamePose(empty.info.pose, (*read)[1].info.pose);
}

TEST(PtxWriterTest, HeaderFollowsTheRowVectorConvention) {
  TempDir dir;
  const std::string path = dir.path() + "/one.ptx";
  Scan scan;
  scan.info.pose.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  scan.info.pose.translation = Eigen::Vector3d(10, 20, 1);
  scan.points.Reset(0);
  scan.points.x = {1};
  scan.points.y = {0};
  scan.points.z = {0};
  ASSERT_TRUE(WriteScans(path, {scan}).ok());
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  ASSERT_TRUE(source.ok());
  ByteStream stream(source->get());
  std::vector<std::string> lines;
  absl::string_view line;
  while (*stream.ReadLine(&line)) lines.emplace_back(line);
  ASSERT_EQ(lines.size(), 11u);
  EXPECT_EQ(lines[0], "1");
  EXPECT_EQ(lines[1], "1");
  EXPECT_EQ(lines[2], "10 20 1");
  // Rows 1-3 of the matrix: the world directions of the scan's x, y and z axes; row 4 the
  // translation. The axis lines repeat rows 1-3.
  const double expected[4][4] = {{0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 1, 0}, {10, 20, 1, 1}};
  for (int row = 0; row < 4; ++row) {
    const std::vector<absl::string_view> values = absl::StrSplit(lines[6 + row], ' ');
    ASSERT_EQ(values.size(), 4u) << lines[6 + row];
    for (int column = 0; column < 4; ++column) {
      double value;
      ASSERT_TRUE(absl::SimpleAtod(values[column], &value));
      EXPECT_NEAR(value, expected[row][column], 1e-15) << row << " " << column;
    }
  }
  for (int row = 0; row < 3; ++row) EXPECT_EQ(absl::StrCat(lines[3 + row], " 0"), lines[6 + row]);
  EXPECT_EQ(lines[10], "1.0000 0.0000 0.0000 0.50000");
}

TEST(PtxWriterTest, RejectsPointsOutOfGridOrder) {
  TempDir dir;
  std::mt19937 random(3);
  Scan scan = GriddedScan(&random, 4, 4, false);
  std::swap(scan.points.row[0], scan.points.row[1]);
  std::swap(scan.points.column[0], scan.points.column[1]);
  absl::Status status = WriteScans(dir.path() + "/bad.ptx", {scan});
  EXPECT_THAT(status.message(), HasSubstr("column by column"));

  scan = GriddedScan(&random, 4, 4, false);
  scan.points.row[3] = 4;
  status = WriteScans(dir.path() + "/bad.ptx", {scan});
  EXPECT_THAT(status.message(), HasSubstr("off the grid"));
}

TEST(PtxWriterTest, UnfinishedFileLeavesNothing) {
  TempDir dir;
  const std::string path = dir.path() + "/unfinished.ptx";
  {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPtxWriter(path);
    ASSERT_TRUE(writer.ok());
    ScanInfo info;
    ASSERT_TRUE((*writer)->BeginScan(info).ok());
    EXPECT_TRUE(std::filesystem::exists(path + ".partial"));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace scanforge
