// Files written by our writer read back by our reader, for every coordinate encoding.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/formats/e57/e57_writer.h"
#include "tests/formats/e57/e57_test_util.h"

namespace scanforge::e57_test {
namespace {

using Coordinates = E57WriterOptions::Coordinates;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

constexpr uint32_t kAllFields = kFieldIntensity | kFieldColor | kFieldRowColumn;

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

struct WrittenScan {
  ScanInfo info;
  PointBlock points;
};

// Writes the scans, each in blocks of the given sizes (cycled), and finishes the file.
absl::Status WriteScans(const std::string& path, const E57WriterOptions& options,
                        const std::vector<WrittenScan>& scans,
                        const std::vector<size_t>& block_sizes) {
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path, options);
  if (!writer.ok()) return writer.status();
  for (const WrittenScan& scan : scans) {
    if (absl::Status s = (*writer)->BeginScan(scan.info); !s.ok()) return s;
    size_t at = 0;
    for (size_t k = 0; at < scan.points.size(); ++k) {
      const size_t n = std::min(block_sizes[k % block_sizes.size()], scan.points.size() - at);
      if (absl::Status s = (*writer)->Write(Slice(scan.points, at, at + n)); !s.ok()) return s;
      at += n;
    }
  }
  return (*writer)->Finish();
}

std::vector<WrittenScan> Survey() {
  std::vector<WrittenScan> scans(3);
  // Bigger than one packet, an odd count, every field, a grid of 997 columns.
  scans[0].info.name = "station 1";
  scans[0].info.guid = "{0b5f0f4e-4c1a-4a57-9d0e-1f2a3b4c5d6e}";
  scans[0].info.pose.rotation = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  scans[0].info.pose.translation = {12.5, -3.25, 1.75};
  scans[0].info.fields = kAllFields;
  scans[0].info.columns = 997;
  scans[0].info.rows = 101;
  scans[0].points = SyntheticPoints(100'003, kAllFields, 997, 1);
  // No points at all.
  scans[1].info.name = "station 2 <empty> & \"quoted\"";
  scans[1].info.pose.rotation = Eigen::AngleAxisd(-1.2, Eigen::Vector3d(1, 2, 3).normalized());
  scans[1].info.pose.translation = {-100, 200, 0.5};
  scans[1].info.fields = kFieldIntensity;
  // Seven points, no attributes, no name or guid.
  scans[2].info.pose.translation = {1, 2, 3};
  scans[2].points = SyntheticPoints(7, 0, 1, 3);
  return scans;
}

class RoundTripTest : public ::testing::TestWithParam<Coordinates> {};

TEST_P(RoundTripTest, PointsAndScanInfoSurvive) {
  E57WriterOptions options;
  options.coordinates = GetParam();
  const TempFile temp(absl::StrCat("roundtrip_", static_cast<int>(GetParam()), ".e57"));
  const std::string& path = temp.path();
  const std::vector<WrittenScan> written = Survey();
  ASSERT_TRUE(WriteScans(path, options, written, {1, 999, 50'000, 4093}).ok());
  EXPECT_FALSE(Exists(path + ".partial"));

  absl::StatusOr<std::vector<ScanData>> read = ReadAllFile(path, 10'000);
  ASSERT_TRUE(read.ok()) << read.status();
  ASSERT_EQ(read->size(), written.size());
  for (size_t s = 0; s < written.size(); ++s) {
    SCOPED_TRACE(absl::StrCat("scan ", s));
    const ScanInfo& in = written[s].info;
    const ScanInfo& out = (*read)[s].info;
    EXPECT_EQ(out.name, in.name.empty() ? absl::StrCat("scan ", s) : in.name);
    if (in.guid.empty()) {
      EXPECT_THAT(out.guid,
                  MatchesRegex("\\{[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-"
                               "[0-9a-f]{12}\\}"));
    } else {
      EXPECT_EQ(out.guid, in.guid);
    }
    EXPECT_TRUE(out.pose.rotation.isApprox(in.pose.rotation, 1e-15));
    EXPECT_EQ(out.pose.translation, in.pose.translation);
    ASSERT_TRUE(out.origin.has_value());
    EXPECT_EQ(*out.origin, in.pose.translation);
    EXPECT_EQ(out.point_count, written[s].points.size());
    EXPECT_EQ(out.fields, in.fields);
    EXPECT_EQ(out.rows, in.rows);
    EXPECT_EQ(out.columns, in.columns);

    const PointBlock& a = written[s].points;
    const PointBlock& b = (*read)[s].points;
    ASSERT_EQ(b.size(), a.size());
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      const double pa[3] = {a.x[i], a.y[i], a.z[i]};
      const double pb[3] = {b.x[i], b.y[i], b.z[i]};
      for (int k = 0; k < 3; ++k) {
        switch (GetParam()) {
          case Coordinates::kFloat:
            ASSERT_EQ(pb[k], static_cast<double>(static_cast<float>(pa[k]))) << i;
            break;
          case Coordinates::kDouble:
            ASSERT_EQ(pb[k], pa[k]) << i;
            break;
          case Coordinates::kScaledInteger:
            worst = std::max(worst, std::abs(pb[k] - pa[k]));
            break;
        }
      }
    }
    EXPECT_LE(worst, options.scale / 2 * (1 + 1e-9));
    EXPECT_EQ(b.intensity, a.intensity);
    EXPECT_EQ(b.red, a.red);
    EXPECT_EQ(b.green, a.green);
    EXPECT_EQ(b.blue, a.blue);
    EXPECT_EQ(b.row, a.row);
    EXPECT_EQ(b.column, a.column);
  }
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, RoundTripTest,
                         ::testing::Values(Coordinates::kFloat, Coordinates::kDouble,
                                           Coordinates::kScaledInteger),
                         CoordinatesName);

TEST(E57RoundTrip, RealFileRewrittenInEveryEncoding) {
  absl::StatusOr<std::vector<ScanData>> original =
      ReadAllFile(SharedE57("tinyCartesianFloatRgb.e57"));
  ASSERT_TRUE(original.ok()) << original.status();
  for (Coordinates c : {Coordinates::kFloat, Coordinates::kDouble, Coordinates::kScaledInteger}) {
    E57WriterOptions options;
    options.coordinates = c;
    options.scale = 1e-5;
    const TempFile temp("rewritten.e57");
    const std::string& path = temp.path();
    std::vector<WrittenScan> scans = {{(*original)[0].info, (*original)[0].points}};
    ASSERT_TRUE(WriteScans(path, options, scans, {1000}).ok());
    absl::StatusOr<std::vector<ScanData>> again = ReadAllFile(path);
    ASSERT_TRUE(again.ok()) << again.status();
    ASSERT_EQ(again->size(), 1u);
    const PointBlock& a = (*original)[0].points;
    const PointBlock& b = (*again)[0].points;
    ASSERT_EQ(b.size(), 2090u);
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_NEAR(b.x[i], a.x[i], options.scale / 2 * 1.0001);
      ASSERT_NEAR(b.z[i], a.z[i], options.scale / 2 * 1.0001);
    }
    EXPECT_EQ(b.red, a.red);
    EXPECT_EQ(b.blue, a.blue);
  }
}

TEST(E57RoundTrip, ScanWithoutGridSizeGetsItFromTheIndices) {
  const TempFile temp("nogrid.e57");
  const std::string& path = temp.path();
  WrittenScan scan;
  scan.info.fields = kFieldRowColumn;
  scan.points = SyntheticPoints(50, kFieldRowColumn, 10, 5);
  ASSERT_TRUE(WriteScans(path, {}, {scan}, {50}).ok());
  absl::StatusOr<std::vector<ScanData>> read = ReadAllFile(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ((*read)[0].info.rows, 5);
  EXPECT_EQ((*read)[0].info.columns, 10);
  EXPECT_EQ((*read)[0].points.row, scan.points.row);
}

TEST(E57RoundTrip, FileWithoutScans) {
  const TempFile temp("noscans.e57");
  const std::string& path = temp.path();
  ASSERT_TRUE(WriteScans(path, {}, {}, {1}).ok());
  absl::StatusOr<std::vector<ScanData>> read = ReadAllFile(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_TRUE(read->empty());
}

TEST(E57Writer, NothingAppearsAtThePathUntilFinish) {
  const TempFile temp("atomic.e57");
  const std::string& path = temp.path();
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path);
  ASSERT_TRUE(writer.ok()) << writer.status();
  ScanInfo info;
  ASSERT_TRUE((*writer)->BeginScan(info).ok());
  ASSERT_TRUE((*writer)->Write(SyntheticPoints(70'000, 0, 1, 9)).ok());
  EXPECT_FALSE(Exists(path));
  EXPECT_TRUE(Exists(path + ".partial"));
  ASSERT_TRUE((*writer)->Finish().ok());
  EXPECT_TRUE(Exists(path));
  EXPECT_FALSE(Exists(path + ".partial"));
  EXPECT_FALSE((*writer)->Finish().ok());
}

TEST(E57Writer, AbandonedWriterLeavesNoFile) {
  const TempFile temp("abandoned.e57");
  const std::string& path = temp.path();
  {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path);
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->BeginScan({}).ok());
    ASSERT_TRUE((*writer)->Write(SyntheticPoints(10, 0, 1, 2)).ok());
  }
  EXPECT_FALSE(Exists(path));
  EXPECT_FALSE(Exists(path + ".partial"));
}

TEST(E57Writer, WriteNeedsAScan) {
  const TempFile temp("noscan.e57");
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(temp.path());
  ASSERT_TRUE(writer.ok());
  EXPECT_EQ((*writer)->Write(SyntheticPoints(1, 0, 1, 2)).code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST(E57Writer, RejectsBadPointsAndStaysFailed) {
  const TempFile temp("bad.e57");
  const std::string& path = temp.path();
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path);
  ASSERT_TRUE(writer.ok());
  ScanInfo info;
  info.name = "far";
  ASSERT_TRUE((*writer)->BeginScan(info).ok());
  PointBlock far = SyntheticPoints(5, 0, 1, 2);
  far.x[3] = 300'000;  // beyond +-2^31 * 0.1 mm
  absl::Status s = (*writer)->Write(far);
  EXPECT_EQ(s.code(), absl::StatusCode::kOutOfRange);
  EXPECT_THAT(s.message(), HasSubstr("scan \"far\" point 3"));
  EXPECT_FALSE((*writer)->Finish().ok());
  writer->reset();
  EXPECT_FALSE(Exists(path));
}

TEST(E57Writer, RejectsNonFiniteCoordinatesAndBadAttributes) {
  const TempFile temp("nan.e57");
  const std::string& path = temp.path();
  for (int which = 0; which < 4; ++which) {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path);
    ASSERT_TRUE(writer.ok());
    ScanInfo info;
    info.fields = kAllFields;
    info.rows = 2;
    info.columns = 2;
    ASSERT_TRUE((*writer)->BeginScan(info).ok());
    PointBlock b = SyntheticPoints(4, kAllFields, 2, 7);
    if (which == 0) b.y[2] = NAN;
    if (which == 1) b.z[1] = INFINITY;
    if (which == 2) b.intensity[0] = 1.5f;
    if (which == 3) b.row[3] = 2;  // outside a 2 x 2 grid
    EXPECT_EQ((*writer)->Write(b).code(), absl::StatusCode::kInvalidArgument) << which;
  }
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path);
  ASSERT_TRUE(writer.ok());
  ScanInfo info;
  info.fields = kFieldColor;
  ASSERT_TRUE((*writer)->BeginScan(info).ok());
  EXPECT_EQ((*writer)->Write(SyntheticPoints(3, 0, 1, 1)).code(),
            absl::StatusCode::kInvalidArgument);  // lacks the colour it declared
  E57WriterOptions bad_scale;
  bad_scale.scale = 0;
  EXPECT_FALSE(OpenE57Writer(path, bad_scale).ok());
}

}  // namespace
}  // namespace scanforge::e57_test
