#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/formats/pcd/lzf.h"
#include "common/formats/pcd/pcd_reader.h"
#include "common/formats/pcd/pcd_writer.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/formats/testing/single_cloud.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

const std::string kData = SCANFORGE_PCD_DATA;

absl::StatusOr<Cloud> ReadAll(std::unique_ptr<ByteSource> source, size_t block_size = 300) {
  return ReadSingleCloud(OpenPcdReader(std::move(source)), block_size);
}

absl::StatusOr<Cloud> ReadFile(const std::string& path) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return source.status();
  return ReadAll(*std::move(source));
}

absl::StatusOr<Cloud> ReadText(std::string bytes) {
  return ReadAll(MemorySource(std::move(bytes), "test.pcd"));
}

// --- Files written by PCL 1.13 (pcl::io::savePCDFile*, see data/README.md) ---------------------

TEST(PclPcdTest, XyzRgbInEveryEncoding) {
  for (const char* file : {"xyzrgb_ascii.pcd", "xyzrgb_binary.pcd", "xyzrgb_compressed.pcd"}) {
    absl::StatusOr<Cloud> cloud = ReadFile(kData + "/" + file);
    ASSERT_TRUE(cloud.ok()) << file << ": " << cloud.status();
    EXPECT_EQ(cloud->scan.fields, kFieldColor) << file;
    EXPECT_EQ(*cloud->scan.point_count, 7u);
    EXPECT_EQ(cloud->scan.rows, 0);
    const PointBlock& p = cloud->points;
    ASSERT_EQ(p.size(), 7u) << file;
    for (int i = 0; i < 7; ++i) {
      EXPECT_DOUBLE_EQ(p.x[i], 0.5 * i) << file << " " << i;
      EXPECT_DOUBLE_EQ(p.y[i], -1.25 * i);
      EXPECT_DOUBLE_EQ(p.z[i], 100 + i);
      EXPECT_EQ(p.red[i], 40 * i);
      EXPECT_EQ(p.green[i], 255 - 30 * i);
      EXPECT_EQ(p.blue[i], 7 * i);
    }
  }
}

TEST(PclPcdTest, OrganizedCloudWithAnInvalidPoint) {
  for (const char* file : {"organized_ascii.pcd", "organized_compressed.pcd"}) {
    absl::StatusOr<Cloud> cloud = ReadFile(kData + "/" + file);
    ASSERT_TRUE(cloud.ok()) << file << ": " << cloud.status();
    EXPECT_EQ(cloud->scan.fields, kFieldIntensity | kFieldRowColumn) << file;
    EXPECT_EQ(cloud->scan.rows, 2);
    EXPECT_EQ(cloud->scan.columns, 3);
    EXPECT_EQ(*cloud->scan.point_count, 6u);
    EXPECT_TRUE(cloud->scan.pose.IsIdentity());  // VIEWPOINT 1 2 3 is not taken as a pose
    EXPECT_FALSE(cloud->scan.origin.has_value());
    const PointBlock& p = cloud->points;
    ASSERT_EQ(p.size(), 5u) << file << ": the NaN point (row 1, column 1) is skipped";
    const int want_row[] = {0, 0, 0, 1, 1}, want_column[] = {0, 1, 2, 0, 2};
    for (size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(p.row[i], want_row[i]) << file << " " << i;
      EXPECT_EQ(p.column[i], want_column[i]);
      EXPECT_DOUBLE_EQ(p.x[i], want_column[i]);
      EXPECT_DOUBLE_EQ(p.y[i], want_row[i]);
      EXPECT_DOUBLE_EQ(p.z[i], 1.5);
      EXPECT_FLOAT_EQ(p.intensity[i], 0.125f * (want_row[i] * 3 + want_column[i]));
    }
  }
}

// 2000 PointXYZRGBNormal points, compressed: LZF back references, and fields (normals,
// curvature) the reader skips.
TEST(PclPcdTest, CompressedWithSkippedFields) {
  absl::StatusOr<Cloud> cloud = ReadFile(kData + "/normals_compressed.pcd");
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  const PointBlock& p = cloud->points;
  ASSERT_EQ(p.size(), 2000u);
  for (int i = 0; i < 2000; ++i) {
    ASSERT_EQ(p.x[i], i % 50) << i;
    ASSERT_EQ(p.y[i], i / 50) << i;
    ASSERT_EQ(p.z[i], 0.01f * (i % 7)) << i;
    ASSERT_EQ(p.red[i], i % 256) << i;
    ASSERT_EQ(p.green[i], 128) << i;
    ASSERT_EQ(p.blue[i], 255 - i % 256) << i;
  }
}

// --- Hand-written files: reader features -------------------------------------------------------

TEST(PcdReaderTest, ArraysPaddingIntegerIntensityAndFloatRgb) {
  // rgb typed F and spelled as a float, as PCL before 1.8 wrote it: 0x00ff8001 is 2.3509e-38.
  float packed;
  const uint32_t bits = 0x00ff8001;
  std::memcpy(&packed, &bits, 4);
  char rgb_text[32];
  std::snprintf(rgb_text, sizeof(rgb_text), "%.9g", packed);
  const std::string text = std::string(
                               "# comment\n"
                               "VERSION .7\n"
                               "FIELDS _ z histogram intensity y rgb x classification\n"
                               "SIZE 1 8 4 2 4 4 4 1\n"
                               "TYPE U F F U I F F U\n"
                               "COUNT 3 1 4 1 1 1 1 1\n"
                               "WIDTH 2\n"
                               "HEIGHT 1\n"
                               "POINTS 2\n"
                               "DATA ascii\n"
                               "1 2 3 0.25 1 2 3 4 65535 -7 ") +
                           rgb_text + " 1.5 2\n" + "0 0 0 -1e3 0 0 0 0 0 2 4278190335 -2.5 6\n";
  absl::StatusOr<Cloud> cloud = ReadText(text);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->scan.fields, kFieldIntensity | kFieldColor | kFieldClassification);
  const PointBlock& p = cloud->points;
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p.x[0], 1.5);
  EXPECT_DOUBLE_EQ(p.y[0], -7);
  EXPECT_DOUBLE_EQ(p.z[0], 0.25);
  EXPECT_FLOAT_EQ(p.intensity[0], 1.0f);  // U 2: divided by 65535
  EXPECT_EQ(p.red[0], 0xff);
  EXPECT_EQ(p.green[0], 0x80);
  EXPECT_EQ(p.blue[0], 0x01);
  EXPECT_EQ(p.classification[0], 2);
  EXPECT_DOUBLE_EQ(p.z[1], -1000);
  EXPECT_EQ(p.red[1], 0);  // 4278190335 = 0xff0000ff: the integer spelling
  EXPECT_EQ(p.blue[1], 0xff);
  EXPECT_EQ(p.classification[1], 6);
}

TEST(PcdReaderTest, BinaryWithoutPointsLineAndEmptyCloud) {
  std::string binary = "FIELDS x y z\nSIZE 4 4 8\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nDATA binary\n";
  for (double v : {1.0, 2.0}) {
    const float f = static_cast<float>(v);
    binary.append(reinterpret_cast<const char*>(&f), 4)
        .append(reinterpret_cast<const char*>(&f), 4);
    binary.append(reinterpret_cast<const char*>(&v), 8);
  }
  absl::StatusOr<Cloud> cloud = ReadText(binary);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  ASSERT_EQ(cloud->points.size(), 2u);
  EXPECT_DOUBLE_EQ(cloud->points.z[1], 2);

  absl::StatusOr<Cloud> empty =
      ReadText("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nPOINTS 0\nDATA binary_compressed\n");
  ASSERT_TRUE(empty.ok()) << empty.status();
  EXPECT_EQ(empty->points.size(), 0u);
}

// --- LZF ----------------------------------------------------------------------------------------

TEST(LzfTest, LiteralsAndOverlappingReferences) {
  // "abc", then a reference of length 7 at distance 3 ("abcabca"), then a literal "Z".
  const std::string in = std::string(
                             "\x02"
                             "abc",
                             4) +
                         std::string("\xa0\x02", 2) + std::string("\x00Z", 2);
  std::string out(11, '\0');
  ASSERT_TRUE(pcd::LzfDecompress(in, absl::MakeSpan(out)).ok());
  EXPECT_EQ(out, "abcabcabcaZ");
}

TEST(LzfTest, DamagedStreamsFailWithTheirOffset) {
  std::string out(16, '\0');
  struct Case {
    std::string in;
    std::string want;
  };
  for (const Case& c : {Case{std::string("\x05"
                                         "ab",
                                         3),
                             "LZF byte 0: literal run past the end of the input"},
                        Case{std::string("\x00"
                                         "a\x20\x05",
                                         4),
                             "LZF byte 2: back reference before the start"},
                        Case{std::string("\x00"
                                         "a\xe0",
                                         3),
                             "LZF byte 2: back reference cut short"},
                        Case{std::string("\x00"
                                         "a\xe0\xff\x00",
                                         5),
                             "LZF byte 2: back reference past the end of the output"},
                        Case{std::string("\x00"
                                         "a",
                                         2),
                             "LZF data ends after 1 of 16 bytes"}}) {
    const absl::Status status = pcd::LzfDecompress(c.in, absl::MakeSpan(out));
    EXPECT_THAT(std::string(status.message()), HasSubstr(c.want));
  }
}

// --- Errors -----------------------------------------------------------------------------------

struct BadPcd {
  std::string name;
  std::string text;
  std::string want;
};

class BadPcdTest : public ::testing::TestWithParam<BadPcd> {};

TEST_P(BadPcdTest, LocatedError) {
  absl::StatusOr<Cloud> cloud = ReadText(GetParam().text);
  ASSERT_FALSE(cloud.ok());
  EXPECT_THAT(std::string(cloud.status().message()), HasSubstr("test.pcd: " + GetParam().want));
}

const std::string kXyz = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

INSTANTIATE_TEST_SUITE_P(
    Header, BadPcdTest,
    ::testing::Values(
        BadPcd{"Empty", "", "line 1: the input ends before the DATA line"},
        BadPcd{"Version", "VERSION 0.5\n", "line 1: only PCD version 0.7"},
        BadPcd{"Keyword", "# x\nCOLOURS 3\n", "line 2: unknown header keyword \"COLOURS\""},
        BadPcd{"Data", kXyz + "WIDTH 1\nDATA binary_zstd\n", "line 6: expected DATA ascii"},
        BadPcd{"NoFields", "WIDTH 1\nDATA ascii\n", "line 2: no FIELDS before DATA"},
        BadPcd{"SizeCount", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n",
               "line 2: SIZE, TYPE and COUNT need one entry for each of the 3 FIELDS"},
        BadPcd{"CountCount", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1\nWIDTH 1\nDATA ascii\n",
               "line 4: SIZE, TYPE and COUNT need one entry"},
        BadPcd{"Size", "FIELDS x y z\nSIZE 4 3 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n",
               "line 2: field y: SIZE 3 is not 1, 2, 4 or 8"},
        BadPcd{"Type", "FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nDATA ascii\n",
               "line 3: field z: TYPE F of SIZE 2 is not I, U or F"},
        BadPcd{"ZeroCount",
               "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 0 1\nWIDTH 1\nDATA ascii\n",
               "line 4: field y: COUNT 0 is not usable"},
        BadPcd{
            "HugeRecord",
            "FIELDS x y z h\nSIZE 4 4 4 8\nTYPE F F F F\nCOUNT 1 1 1 999999\nWIDTH 1\nDATA ascii\n",
            "line 1: points of more than 1048576 bytes"},
        BadPcd{"NoZ", "FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n",
               "line 1: no single-valued field z"},
        BadPcd{"NoWidth", kXyz + "DATA ascii\n", "line 5: no WIDTH before DATA"},
        BadPcd{"Width", kXyz + "WIDTH -1\nDATA ascii\n", "line 5: expected \"WIDTH <count>\""},
        BadPcd{"Viewpoint", kXyz + "WIDTH 1\nVIEWPOINT 0 0 0\nDATA ascii\n",
               "line 6: expected VIEWPOINT"},
        BadPcd{"Overflow", kXyz + "WIDTH 18446744073709551615\nHEIGHT 2\nDATA ascii\n",
               "line 5: WIDTH * HEIGHT overflows"},
        BadPcd{"Points", kXyz + "WIDTH 3\nHEIGHT 2\nPOINTS 5\nDATA ascii\n",
               "line 7: POINTS 5 is not WIDTH * HEIGHT = 6"}),
    [](const auto& info) { return info.param.name; });

INSTANTIATE_TEST_SUITE_P(
    Data, BadPcdTest,
    ::testing::Values(
        BadPcd{"AsciiNotANumber", kXyz + "WIDTH 2\nDATA ascii\n1 2 3\n1 two 3\n",
               "line 8: point 1 field y: \"two\" is not a number"},
        BadPcd{"AsciiValues", kXyz + "WIDTH 2\nDATA ascii\n1 2 3\n1 2\n",
               "line 8: point 1 has 2 values, the fields 3"},
        BadPcd{"AsciiTruncated", kXyz + "WIDTH 3\nDATA ascii\n1 2 3\n",
               "line 8: the input ends at point 1 of 3"},
        BadPcd{"BinaryLyingPoints", kXyz + "WIDTH 3\nDATA binary\n" + std::string(35, '\0'),
               "offset 67: 3 points of 12 bytes do not fit in the input's 102 bytes"},
        BadPcd{"CompressedNoSizes", kXyz + "WIDTH 3\nDATA binary_compressed\n1234",
               "offset 78: the input ends before the compressed sizes"},
        BadPcd{"CompressedWrongSize",
               kXyz + "WIDTH 3\nDATA binary_compressed\n" + std::string("\x04\0\0\0\x23\0\0\0", 8),
               "offset 82: uncompressed size 35 is not POINTS 3 * 12 bytes per point"},
        BadPcd{"CompressedPastEnd",
               kXyz + "WIDTH 3\nDATA binary_compressed\n" + std::string("\x04\0\0\0\x24\0\0\0", 8),
               "offset 78: compressed size 4 runs past the end of the input"},
        BadPcd{"CompressedBomb",
               kXyz + "WIDTH 1000000\nDATA binary_compressed\n" +
                   std::string("\x02\0\0\0\x00\x1b\xb7\x00\x00\x00", 10),
               "offset 84: 2 LZF bytes cannot expand to 12000000"},
        BadPcd{"CompressedDamaged",
               kXyz + "WIDTH 1\nDATA binary_compressed\n" +
                   std::string("\x02\0\0\0\x0c\0\0\0\x20\x05", 10),
               "offset 86: binary_compressed data: LZF byte 0: back reference before the start"}),
    [](const auto& info) { return info.param.name; });

// --- Writer -----------------------------------------------------------------------------------

PointBlock RandomBlock(size_t n, uint32_t fields, std::mt19937* random) {
  PointBlock block;
  block.Reset(fields);
  std::uniform_real_distribution<double> coordinate(-1000, 1000);
  std::uniform_real_distribution<float> unit(0, 1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (size_t i = 0; i < n; ++i) {
    block.x.push_back(coordinate(*random));
    block.y.push_back(coordinate(*random));
    block.z.push_back(coordinate(*random) / 100);
    if (block.has(kFieldIntensity)) block.intensity.push_back(unit(*random));
    if (block.has(kFieldColor)) {
      block.red.push_back(byte(*random));
      block.green.push_back(byte(*random));
      block.blue.push_back(byte(*random));
    }
    if (block.has(kFieldClassification)) block.classification.push_back(byte(*random));
  }
  return block;
}

class PcdRoundTripTest : public ::testing::TestWithParam<bool> {};

TEST_P(PcdRoundTripTest, PointsComeBackAsFloats) {
  TempDir dir;
  const std::string path = dir.path() + "/cloud.pcd";
  const uint32_t fields = kFieldIntensity | kFieldColor | kFieldClassification;
  std::mt19937 random(GetParam() ? 1 : 2);
  std::vector<PointBlock> blocks;
  for (size_t n : {700, 0, 1, 300}) blocks.push_back(RandomBlock(n, fields, &random));
  {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPcdWriter(path, {GetParam()});
    ASSERT_TRUE(writer.ok()) << writer.status();
    ScanInfo scan;
    scan.fields = fields;
    ASSERT_TRUE((*writer)->BeginScan(scan).ok());
    for (const PointBlock& block : blocks) ASSERT_TRUE((*writer)->Write(block).ok());
    ASSERT_FALSE(std::filesystem::exists(path));
    ASSERT_TRUE((*writer)->Finish().ok());
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  }
  PointBlock want;
  want.Reset(fields);
  for (const PointBlock& block : blocks) AppendPoints(block, &want);
  absl::StatusOr<Cloud> cloud = ReadFile(path);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->scan.name, "cloud");
  EXPECT_EQ(cloud->scan.fields, fields);
  EXPECT_EQ(*cloud->scan.point_count, want.size());
  const PointBlock& got = cloud->points;
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(got.x[i], static_cast<float>(want.x[i])) << i;
    ASSERT_EQ(got.y[i], static_cast<float>(want.y[i])) << i;
    ASSERT_EQ(got.z[i], static_cast<float>(want.z[i])) << i;
    ASSERT_EQ(got.intensity[i], want.intensity[i]) << i;
    ASSERT_EQ(got.red[i], want.red[i]) << i;
    ASSERT_EQ(got.green[i], want.green[i]) << i;
    ASSERT_EQ(got.blue[i], want.blue[i]) << i;
    ASSERT_EQ(got.classification[i], want.classification[i]) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, PcdRoundTripTest, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Binary" : "Ascii"; });

TEST(PcdWriterTest, ScansAreWrittenInWorldCoordinates) {
  TempDir dir;
  const std::string path = dir.path() + "/world.pcd";
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPcdWriter(path);
  ASSERT_TRUE(writer.ok()) << writer.status();
  std::vector<ScanInfo> scans(2);
  scans[0].fields = kFieldClassification;
  scans[0].pose.translation = {10, 20, 30};
  scans[1].pose.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
  scans[1].pose.translation = {-5, 0, 1};
  PointBlock ground;
  ground.Reset(kFieldClassification);
  ground.x = {1, 0};
  ground.y = {0, 2};
  ground.z = {0, 3};
  ground.classification = {2, 1};
  PointBlock plain;
  plain.Reset(0);
  plain.x = {1};
  plain.y = {0};
  plain.z = {0};
  ASSERT_TRUE((*writer)->BeginScan(scans[0]).ok());
  ASSERT_TRUE((*writer)->Write(ground).ok());
  ASSERT_TRUE((*writer)->BeginScan(scans[1]).ok());
  ASSERT_TRUE((*writer)->Write(plain).ok());
  ASSERT_TRUE((*writer)->Finish().ok());

  absl::StatusOr<Cloud> cloud = ReadFile(path);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->scan.fields, kFieldClassification);
  const PointBlock& p = cloud->points;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p.x[0], 11);
  EXPECT_DOUBLE_EQ(p.y[1], 22);
  EXPECT_DOUBLE_EQ(p.z[1], 33);
  EXPECT_EQ(p.classification[0], 2);
  EXPECT_NEAR(p.x[2], -5, 1e-6);
  EXPECT_NEAR(p.y[2], 1, 1e-6);
  EXPECT_DOUBLE_EQ(p.z[2], 1);
  EXPECT_EQ(p.classification[2], 0);
}

TEST(PcdWriterTest, HeaderAndErrors) {
  TempDir dir;
  const std::string path = dir.path() + "/h.pcd";
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPcdWriter(path, {false});
  ASSERT_TRUE(writer.ok());
  PointBlock block;
  block.Reset(kFieldColor);
  block.x = {1.25};
  block.y = {-2};
  block.z = {1e-7};
  block.red = {1};
  block.green = {2};
  block.blue = {3};
  EXPECT_EQ((*writer)->Write(block).code(), absl::StatusCode::kFailedPrecondition);
  ScanInfo scan;
  scan.name = "s";
  scan.fields = kFieldColor;
  ASSERT_TRUE((*writer)->BeginScan(scan).ok());
  ASSERT_TRUE((*writer)->Write(block).ok());
  block.z = {1e39};
  EXPECT_THAT(std::string((*writer)->Write(block).message()),
              HasSubstr("scan 's' point 1: coordinate not finite as a float"));
  block.red.clear();
  EXPECT_EQ((*writer)->Write(block).code(), absl::StatusCode::kInvalidArgument);
  ASSERT_TRUE((*writer)->Finish().ok());
  EXPECT_EQ(Slurp(path),
            "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\n"
            "SIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 00000000000000000001\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 00000000000000000001\nDATA ascii\n"
            "1.25 -2 1e-07 4278256131\n");
}

TEST(PcdWriterTest, WithoutFinishNothingIsLeft) {
  TempDir dir;
  const std::string path = dir.path() + "/gone.pcd";
  {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPcdWriter(path);
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->BeginScan(ScanInfo()).ok());
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  EXPECT_FALSE(OpenPcdWriter(dir.path() + "/missing/x.pcd").ok());
}

// Truncations of binary and compressed files fail with an error naming the input.
TEST(PcdReaderTest, TruncatedAtEveryOffset) {
  TempDir dir;
  const std::string path = dir.path() + "/t.pcd";
  {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPcdWriter(path);
    ASSERT_TRUE(writer.ok());
    ScanInfo scan;
    scan.fields = kFieldIntensity | kFieldColor;
    ASSERT_TRUE((*writer)->BeginScan(scan).ok());
    std::mt19937 random(3);
    ASSERT_TRUE((*writer)->Write(RandomBlock(5, scan.fields, &random)).ok());
    ASSERT_TRUE((*writer)->Finish().ok());
  }
  for (const std::string& bytes : {Slurp(path), Slurp(kData + "/xyzrgb_compressed.pcd")}) {
    ASSERT_TRUE(ReadText(bytes).ok());
    for (size_t size = 0; size < bytes.size(); ++size) {
      absl::StatusOr<Cloud> cloud = ReadText(bytes.substr(0, size));
      ASSERT_FALSE(cloud.ok()) << size;
      EXPECT_THAT(std::string(cloud.status().message()), HasSubstr("test.pcd: ")) << size;
    }
  }
}

}  // namespace
}  // namespace scanforge
