#include "common/formats/xyz/xyz_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/formats/xyz/xyz_reader.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

struct Scan {
  ScanInfo info;
  PointBlock points;
};

Scan RandomScan(std::mt19937* random, uint32_t fields, int points) {
  std::uniform_real_distribution<double> unit(-1, 1);
  Scan scan;
  scan.info.name = "scan";
  scan.info.fields = fields;
  scan.info.pose.rotation =
      Eigen::Quaterniond(unit(*random), unit(*random), unit(*random), unit(*random)).normalized();
  scan.info.pose.translation =
      Eigen::Vector3d(500000, 5400000, 200) + 100 * Eigen::Vector3d::Random();
  PointBlock& p = scan.points;
  p.Reset(fields);
  for (int i = 0; i < points; ++i) {
    p.x.push_back(50 * unit(*random));
    p.y.push_back(50 * unit(*random));
    p.z.push_back(50 * unit(*random));
    if (fields & kFieldIntensity)
      p.intensity.push_back(static_cast<float>(unit(*random) / 2 + 0.5));
    if (fields & kFieldColor) {
      p.red.push_back(static_cast<uint8_t>((*random)()));
      p.green.push_back(static_cast<uint8_t>((*random)()));
      p.blue.push_back(static_cast<uint8_t>((*random)()));
    }
  }
  return scan;
}

absl::Status WriteScans(const std::string& path, const std::vector<Scan>& scans,
                        const XyzWriterOptions& options = {}) {
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenXyzWriter(path, options);
  if (!writer.ok()) return writer.status();
  for (const Scan& scan : scans) {
    if (absl::Status s = (*writer)->BeginScan(scan.info); !s.ok()) return s;
    if (absl::Status s = (*writer)->Write(scan.points); !s.ok()) return s;
  }
  return (*writer)->Finish();
}

absl::StatusOr<Scan> ReadFile(const std::string& path) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return source.status();
  absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenXyzReader(std::move(*source));
  if (!reader.ok()) return reader.status();
  absl::StatusOr<std::optional<ScanInfo>> info = (*reader)->NextScan();
  if (!info.ok()) return info.status();
  Scan scan{**info, {}};
  absl::StatusOr<size_t> n = (*reader)->Read(1 << 20, &scan.points);
  if (!n.ok()) return n.status();
  return scan;
}

TEST(XyzWriterTest, ScansRoundTripInTheWorldFrame) {
  TempDir dir;
  std::mt19937 random(5);
  const uint32_t all = kFieldIntensity | kFieldColor;
  const std::vector<Scan> scans = {RandomScan(&random, all, 300), RandomScan(&random, all, 200)};
  for (char separator : {' ', '\t', ',', ';'}) {
    SCOPED_TRACE(static_cast<int>(separator));
    const std::string path = dir.path() + "/cloud.xyz";
    XyzWriterOptions options;
    options.separator = separator;
    ASSERT_TRUE(WriteScans(path, scans, options).ok());
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
    absl::StatusOr<Scan> read = ReadFile(path);
    ASSERT_TRUE(read.ok()) << read.status();
    EXPECT_EQ(read->info.name, "cloud");
    EXPECT_EQ(read->info.fields, all);
    ASSERT_EQ(read->points.size(), 500u);
    size_t k = 0;
    for (const Scan& scan : scans) {
      for (size_t i = 0; i < scan.points.size(); ++i, ++k) {
        const Eigen::Vector3d world =
            scan.info.pose.Apply({scan.points.x[i], scan.points.y[i], scan.points.z[i]});
        const Eigen::Vector3d actual(read->points.x[k], read->points.y[k], read->points.z[k]);
        // 4 decimals: within half of 0.1 mm, plus the arithmetic of the transform.
        EXPECT_LT((actual - world).cwiseAbs().maxCoeff(), 0.5e-4 + 1e-8) << k;
        EXPECT_NEAR(read->points.intensity[k], scan.points.intensity[i], 0.5e-5 + 1e-7) << k;
        EXPECT_EQ(read->points.red[k], scan.points.red[i]) << k;
        EXPECT_EQ(read->points.green[k], scan.points.green[i]) << k;
        EXPECT_EQ(read->points.blue[k], scan.points.blue[i]) << k;
      }
    }
  }
}

TEST(XyzWriterTest, ColumnsFromOptions) {
  TempDir dir;
  std::mt19937 random(9);
  const Scan scan = RandomScan(&random, kFieldIntensity | kFieldColor, 10);
  const std::string path = dir.path() + "/cloud.xyz";
  for (uint32_t columns : {0u, uint32_t{kFieldIntensity}, uint32_t{kFieldColor}}) {
    XyzWriterOptions options;
    options.columns = columns;
    ASSERT_TRUE(WriteScans(path, {scan}, options).ok());
    absl::StatusOr<Scan> read = ReadFile(path);
    ASSERT_TRUE(read.ok()) << read.status();
    EXPECT_EQ(read->info.fields, columns);
    EXPECT_EQ(read->points.size(), 10u);
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_THAT(text.str(),
              ::testing::MatchesRegex("(-?[0-9]+\\.[0-9]{4} -?[0-9]+\\.[0-9]{4} "
                                      "-?[0-9]+\\.[0-9]{4} [0-9]+ [0-9]+ [0-9]+\n){10}"));
}

TEST(XyzWriterTest, EveryScanMustHaveTheFileColumns) {
  TempDir dir;
  std::mt19937 random(1);
  const std::string path = dir.path() + "/cloud.xyz";
  // The first scan decides: intensity and colour; the second has no colour.
  absl::Status status = WriteScans(path, {RandomScan(&random, kFieldIntensity | kFieldColor, 3),
                                          RandomScan(&random, kFieldIntensity, 3)});
  EXPECT_THAT(status.message(), HasSubstr("has no colour"));
  XyzWriterOptions options;
  options.columns = kFieldIntensity;
  status = WriteScans(path, {RandomScan(&random, kFieldColor, 3)}, options);
  EXPECT_THAT(status.message(), HasSubstr("has no intensity"));
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST(XyzWriterTest, RejectsBadOptions) {
  XyzWriterOptions options;
  options.separator = '|';
  EXPECT_FALSE(OpenXyzWriter("/tmp/never.xyz", options).ok());
  options = {};
  options.columns = kFieldRowColumn;
  EXPECT_FALSE(OpenXyzWriter("/tmp/never.xyz", options).ok());
}

}  // namespace
}  // namespace scanforge
