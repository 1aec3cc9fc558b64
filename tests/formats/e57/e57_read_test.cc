// The reader against files written by other software (shared/data/e57, see its README).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/formats/e57/e57_test_util.h"

namespace scanforge::e57_test {
namespace {

using ::testing::HasSubstr;

// The bunny's bounding box, as bunnyDouble.e57 holds it.
const Box& BunnyBox() {
  static const Box box = [] {
    Box b;
    b.min = {-0.094688999999999995, 0.040010999999999998, -0.061872999999999997};
    b.max = {0.061008999999999994, 0.18732099999999999, 0.058798999999999997};
    return b;
  }();
  return box;
}

class BunnyTest : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(BunnyTest, ReadsAllPointsWithinTheEncodingsPrecision) {
  const auto [file, tolerance] = GetParam();
  absl::StatusOr<std::vector<ScanData>> scans = ReadAllFile(SharedE57(file));
  ASSERT_TRUE(scans.ok()) << scans.status();
  ASSERT_EQ(scans->size(), 1u);
  const ScanData& bunny = (*scans)[0];
  EXPECT_EQ(bunny.info.name, "bunny");
  EXPECT_EQ(bunny.info.guid, "{9CA24C38-C93E-40E8-A366-F49977C7E3EB}");
  EXPECT_EQ(bunny.info.point_count, 30571u);
  EXPECT_EQ(bunny.info.fields, 0u);
  EXPECT_TRUE(bunny.info.pose.IsIdentity());
  ASSERT_EQ(bunny.points.size(), 30571u);
  const Box box = BoundsOf(bunny.points);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(box.min[i], BunnyBox().min[i], tolerance) << file << " axis " << i;
    EXPECT_NEAR(box.max[i], BunnyBox().max[i], tolerance) << file << " axis " << i;
  }
}

// Floats to their precision; the integer files use a scale of 1e-6 m.
INSTANTIATE_TEST_SUITE_P(AllEncodings, BunnyTest,
                         ::testing::Values(std::pair{"bunnyDouble.e57", 1e-12},
                                           std::pair{"bunnyFloat.e57", 1e-6},
                                           std::pair{"bunnyInt19.e57", 1e-6},
                                           std::pair{"bunnyInt32.e57", 1e-6}),
                         [](const auto& info) {
                           // "bunnyInt19.e57" -> "Int19"
                           const std::string file = info.param.first;
                           return file.substr(5, file.size() - 9);
                         });

TEST(E57Read, BunnyEncodingsAgreePointByPoint) {
  absl::StatusOr<std::vector<ScanData>> reference = ReadAllFile(SharedE57("bunnyDouble.e57"));
  ASSERT_TRUE(reference.ok()) << reference.status();
  for (const char* file : {"bunnyFloat.e57", "bunnyInt19.e57", "bunnyInt32.e57"}) {
    absl::StatusOr<std::vector<ScanData>> other = ReadAllFile(SharedE57(file));
    ASSERT_TRUE(other.ok()) << other.status();
    const PointBlock& a = (*reference)[0].points;
    const PointBlock& b = (*other)[0].points;
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      worst = std::max(
          {worst, std::abs(a.x[i] - b.x[i]), std::abs(a.y[i] - b.y[i]), std::abs(a.z[i] - b.z[i])});
    }
    EXPECT_LE(worst, 1e-6) << file;
  }
}

TEST(E57Read, TinyCartesianFloatRgbHasColour) {
  absl::StatusOr<std::vector<ScanData>> scans = ReadAllFile(SharedE57("tinyCartesianFloatRgb.e57"));
  ASSERT_TRUE(scans.ok()) << scans.status();
  ASSERT_EQ(scans->size(), 1u);
  const ScanData& scan = (*scans)[0];
  EXPECT_EQ(scan.info.name, "exp2.fls.subsampled");
  EXPECT_EQ(scan.info.fields, static_cast<uint32_t>(kFieldColor));
  ASSERT_EQ(scan.points.size(), 2090u);
  ASSERT_EQ(scan.points.red.size(), 2090u);
  // The first point as CloudCompare exported it.
  EXPECT_FLOAT_EQ(scan.points.x[0], -8.673629760742188);
  EXPECT_FLOAT_EQ(scan.points.y[0], 4.575418472290039);
  EXPECT_FLOAT_EQ(scan.points.z[0], 295.5494689941406);
  EXPECT_EQ(scan.points.red[0], 219);
  EXPECT_EQ(scan.points.green[0], 218);
  EXPECT_EQ(scan.points.blue[0], 222);
  const Box box = BoundsOf(scan.points);
  EXPECT_NEAR(box.min.x(), -9.7795295715332031, 1e-6);
  EXPECT_NEAR(box.max.z(), 298.53216552734375, 1e-6);
}

TEST(E57Read, IntegerAndScaledIntegerIntensityAreNormalised) {
  for (const char* file : {"integer_intensity.e57", "scaled_integer_intensity.e57"}) {
    absl::StatusOr<std::vector<ScanData>> scans = ReadAllFile(SharedE57(file));
    ASSERT_TRUE(scans.ok()) << scans.status();
    ASSERT_EQ(scans->size(), 1u) << file;
    const ScanData& scan = (*scans)[0];
    EXPECT_TRUE(scan.info.fields & kFieldIntensity) << file;
    ASSERT_EQ(scan.points.size(), 2u) << file;
    ASSERT_EQ(scan.points.intensity.size(), 2u) << file;
    for (float v : scan.points.intensity) {
      EXPECT_GE(v, 0.0f) << file;
      EXPECT_LE(v, 1.0f) << file;
    }
    // The two points sit at the two ends of the limits.
    EXPECT_FLOAT_EQ(scan.points.intensity[0], 0.0f) << file;
    EXPECT_FLOAT_EQ(scan.points.intensity[1], 1.0f) << file;
  }
}

TEST(E57Read, ImagesAndExtensionsAreIgnored) {
  absl::StatusOr<std::vector<ScanData>> images = ReadAllFile(SharedE57("tiny_pc_and_images.e57"));
  ASSERT_TRUE(images.ok()) << images.status();
  ASSERT_EQ(images->size(), 1u);
  EXPECT_EQ((*images)[0].points.size(), 2u);
  EXPECT_EQ((*images)[0].info.name, "scan 0");  // no name in the file

  absl::StatusOr<std::vector<ScanData>> extension =
      ReadAllFile(SharedE57("tiny_pc_with_extension.e57"));
  ASSERT_TRUE(extension.ok()) << extension.status();
  ASSERT_EQ(extension->size(), 1u);
  ASSERT_EQ((*extension)[0].points.size(), 1u);
  EXPECT_EQ((*extension)[0].points.x[0], 1.0);
  EXPECT_EQ((*extension)[0].points.y[0], 2.0);
  EXPECT_EQ((*extension)[0].points.z[0], 3.0);
}

TEST(E57Read, EmptyPointCloud) {
  absl::StatusOr<std::vector<ScanData>> scans = ReadAllFile(SharedE57("empty_pc.e57"));
  ASSERT_TRUE(scans.ok()) << scans.status();
  ASSERT_EQ(scans->size(), 1u);
  EXPECT_EQ((*scans)[0].info.point_count, 0u);
  EXPECT_EQ((*scans)[0].points.size(), 0u);
}

TEST(E57Read, CorruptCrcNamesThePage) {
  absl::StatusOr<std::vector<ScanData>> scans = ReadAllFile(SharedE57("corrupt_crc.e57"));
  ASSERT_FALSE(scans.ok());
  EXPECT_EQ(scans.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(scans.status().message(), HasSubstr("corrupt_crc.e57"));
  EXPECT_THAT(scans.status().message(), HasSubstr("page 33 (byte offset 33792)"));
  EXPECT_THAT(scans.status().message(), HasSubstr("CRC-32C"));
}

TEST(E57Read, SmallBlocksGiveTheSamePoints) {
  absl::StatusOr<std::vector<ScanData>> whole = ReadAllFile(SharedE57("bunnyInt19.e57"), 1 << 20);
  absl::StatusOr<std::vector<ScanData>> pieces = ReadAllFile(SharedE57("bunnyInt19.e57"), 7);
  ASSERT_TRUE(whole.ok()) << whole.status();
  ASSERT_TRUE(pieces.ok()) << pieces.status();
  EXPECT_EQ((*whole)[0].points.x, (*pieces)[0].points.x);
  EXPECT_EQ((*whole)[0].points.z, (*pieces)[0].points.z);
}

TEST(E57Read, SkippingAScanMovesToTheNext) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(SharedE57("bunnyFloat.e57"));
  ASSERT_TRUE(source.ok());
  absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenE57Reader(*std::move(source));
  ASSERT_TRUE(reader.ok()) << reader.status();
  absl::StatusOr<std::optional<ScanInfo>> first = (*reader)->NextScan();
  ASSERT_TRUE(first.ok() && first->has_value());
  PointBlock block;
  ASSERT_TRUE((*reader)->Read(10, &block).ok());
  absl::StatusOr<std::optional<ScanInfo>> end = (*reader)->NextScan();
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(end->has_value());
  absl::StatusOr<size_t> after = (*reader)->Read(10, &block);
  ASSERT_TRUE(after.ok());
  EXPECT_EQ(*after, 0u);
}

}  // namespace
}  // namespace scanforge::e57_test
