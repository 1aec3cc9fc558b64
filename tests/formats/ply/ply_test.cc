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

#include "common/formats/ply/ply_reader.h"
#include "common/formats/ply/ply_writer.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/formats/testing/single_cloud.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;
using Encoding = PlyWriterOptions::Encoding;

const std::string kData = SCANFORGE_PLY_DATA;

absl::StatusOr<Cloud> ReadAll(std::unique_ptr<ByteSource> source, size_t block_size = 100) {
  return ReadSingleCloud(OpenPlyReader(std::move(source)), block_size);
}

absl::StatusOr<Cloud> ReadFile(const std::string& path) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return source.status();
  return ReadAll(*std::move(source));
}

absl::StatusOr<Cloud> ReadText(std::string bytes) {
  return ReadAll(MemorySource(std::move(bytes), "test.ply"));
}

// Binary values in either byte order, for hand-built files.
class Bytes {
 public:
  explicit Bytes(bool big_endian) : big_endian_(big_endian) {}
  template <typename T>
  Bytes& Add(T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_endian_) std::reverse(raw, raw + sizeof(T));
    data_.append(raw, sizeof(T));
    return *this;
  }
  const std::string& data() const { return data_; }

 private:
  bool big_endian_;
  std::string data_;
};

// --- Files written by PCL 1.13 (pcl::io::savePLYFile*) -----------------------------------------

// Seven PointXYZRGB points (x = 0.5 i, y = -1.25 i, z = 100 + i, rgb = 40 i, 255 - 30 i, 7 i),
// then an empty face element and a camera element after the vertices.
TEST(PclPlyTest, AsciiAndBinary) {
  for (const char* file : {"xyzrgb_ascii.ply", "xyzrgb_binary.ply"}) {
    absl::StatusOr<Cloud> cloud = ReadFile(kData + "/" + file);
    ASSERT_TRUE(cloud.ok()) << file << ": " << cloud.status();
    EXPECT_EQ(cloud->scan.fields, kFieldColor) << file;
    EXPECT_EQ(*cloud->scan.point_count, 7u);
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

// --- Hand-written files: reader features -------------------------------------------------------

TEST(PlyReaderTest, AsciiSkipsOtherElementsAndProperties) {
  const std::string text =
      "ply\r\n"
      "format ascii 1.0\r\n"
      "comment made by hand\r\n"
      "obj_info nothing\r\n"
      "element face 2\r\n"
      "property list uchar int vertex_indices\r\n"
      "property float quality\r\n"
      "element vertex 3\r\n"
      "property double z\r\n"
      "property float nx\r\n"
      "property list uchar float tags\r\n"
      "property double x\r\n"
      "property ushort red\r\n"
      "property ushort green\r\n"
      "property ushort blue\r\n"
      "property float scalar_intensity\r\n"
      "property float y\r\n"
      "property uchar classification\r\n"
      "element edge 1\r\n"
      "property int vertex1\r\n"
      "end_header\r\n"
      "3 0 1 2 0.5\r\n"
      "4 0 1 2 0 1\r\n"
      "1.5 0 2 7 8 -1e3 65535 256 0 0.25 2.5 2\r\n"
      "  -2\t0 0 1e-3 128 32768 255 1.5 -0.5 31  \r\n"
      "0 0 1 5 0 0 0 0 -1 0 0\r\n"
      "7\r\n";
  absl::StatusOr<Cloud> cloud = ReadText(text);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->scan.name, "test");
  EXPECT_EQ(cloud->scan.fields, kFieldIntensity | kFieldColor | kFieldClassification);
  const PointBlock& p = cloud->points;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p.x[0], -1000);
  EXPECT_DOUBLE_EQ(p.y[0], 2.5);
  EXPECT_DOUBLE_EQ(p.z[0], 1.5);
  EXPECT_EQ(p.red[0], 255);  // ushort: the high byte
  EXPECT_EQ(p.green[0], 1);
  EXPECT_FLOAT_EQ(p.intensity[0], 0.25f);
  EXPECT_EQ(p.classification[0], 2);
  EXPECT_DOUBLE_EQ(p.x[1], 0.001);
  EXPECT_DOUBLE_EQ(p.z[1], -2);
  EXPECT_FLOAT_EQ(p.intensity[1], 1.0f);  // floats are [0, 1], clamped
  EXPECT_EQ(p.classification[1], 31);
  EXPECT_EQ(p.green[1], 128);
  EXPECT_FLOAT_EQ(p.intensity[2], 0.0f);
}

TEST(PlyReaderTest, BigEndianWithListsBeforeAndInsideVertices) {
  Bytes data(/*big_endian=*/true);
  // Two faces: a triangle and a quad.
  data.Add<uint8_t>(3).Add<int32_t>(0).Add<int32_t>(1).Add<int32_t>(2);
  data.Add<uint8_t>(4).Add<int32_t>(0).Add<int32_t>(1).Add<int32_t>(2).Add<int32_t>(3);
  for (int i = 0; i < 4; ++i) {
    data.Add<float>(1.5f * i).Add<int16_t>(static_cast<int16_t>(-i));
    data.Add<uint16_t>(static_cast<uint16_t>(i));  // a list of i doubles
    for (int k = 0; k < i; ++k) data.Add<double>(k);
    data.Add<double>(-3.0 * i).Add<float>(0.5f).Add<float>(0.25f).Add<float>(1.0f);
    data.Add<uint16_t>(static_cast<uint16_t>(1000 * i));
  }
  const std::string header =
      "ply\nformat binary_big_endian 1.0\n"
      "element face 2\nproperty list uchar int vertex_indices\n"
      "element vertex 4\nproperty float x\nproperty short y\n"
      "property list ushort double tags\nproperty double z\nproperty float red\n"
      "property float green\nproperty float blue\nproperty ushort intensity\n"
      "element camera 1\nproperty float focal\nend_header\n";
  absl::StatusOr<Cloud> cloud = ReadText(header + data.data() + Bytes(true).Add<float>(1).data());
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  const PointBlock& p = cloud->points;
  ASSERT_EQ(p.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(p.x[i], 1.5 * i);
    EXPECT_DOUBLE_EQ(p.y[i], -i);
    EXPECT_DOUBLE_EQ(p.z[i], -3.0 * i);
    EXPECT_EQ(p.red[i], 128);  // 0.5 of 255, rounded
    EXPECT_EQ(p.green[i], 64);
    EXPECT_EQ(p.blue[i], 255);
    EXPECT_FLOAT_EQ(p.intensity[i], 1000.0f * i / 65535);
  }
}

TEST(PlyReaderTest, NonFiniteVerticesAreSkipped) {
  absl::StatusOr<Cloud> cloud = ReadText(
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n1 2 3\nnan nan nan\n4 inf 6\n7 8 9\n");
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  ASSERT_EQ(cloud->points.size(), 2u);
  EXPECT_EQ(*cloud->scan.point_count, 4u);
  EXPECT_DOUBLE_EQ(cloud->points.x[1], 7);
}

TEST(PlyReaderTest, EmptyVertexElement) {
  absl::StatusOr<Cloud> cloud = ReadText(
      "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n");
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->points.size(), 0u);
}

// The fuzzer's hand-made seeds are valid, so that its mutations start from accepted input.
TEST(PlyReaderTest, FuzzSeedsAreValid) {
  absl::StatusOr<Cloud> ascii = ReadFile(std::string(SCANFORGE_PLY_SEEDS) + "/faces_ascii.ply");
  ASSERT_TRUE(ascii.ok()) << ascii.status();
  EXPECT_EQ(ascii->points.size(), 3u);
  absl::StatusOr<Cloud> binary =
      ReadFile(std::string(SCANFORGE_PLY_SEEDS) + "/lists_big_endian.ply");
  ASSERT_TRUE(binary.ok()) << binary.status();
  ASSERT_EQ(binary->points.size(), 4u);
  EXPECT_DOUBLE_EQ(binary->points.z[3], -9);
}

// --- Errors -----------------------------------------------------------------------------------

struct BadPly {
  std::string name;
  std::string text;
  std::string want;
};

class BadPlyTest : public ::testing::TestWithParam<BadPly> {};

TEST_P(BadPlyTest, LocatedError) {
  absl::StatusOr<Cloud> cloud = ReadText(GetParam().text);
  ASSERT_FALSE(cloud.ok());
  EXPECT_THAT(std::string(cloud.status().message()), HasSubstr("test.ply: " + GetParam().want));
}

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";

INSTANTIATE_TEST_SUITE_P(
    Header, BadPlyTest,
    ::testing::Values(
        BadPly{"Empty", "", "line 1: the input ends before end_header"},
        BadPly{"NotPly", "PLY\nformat ascii 1.0\n", "line 1: not a PLY file"},
        BadPly{"NoEndHeader", "ply\nformat ascii 1.0\nelement vertex 1\n",
               "line 4: the input ends before end_header"},
        BadPly{"Encoding", "ply\nformat binary 1.0\nend_header\n",
               "line 2: unknown encoding \"binary\""},
        BadPly{"Version", "ply\nformat ascii 2.0\nend_header\n", "line 2: expected \"format"},
        BadPly{"NoFormat", "ply\nelement vertex 1\n" + kXyz + "end_header\n",
               "line 6: no format line"},
        BadPly{"Count", "ply\nformat ascii 1.0\nelement vertex -1\n",
               "line 3: expected \"element <name> <count>\""},
        BadPly{"Type", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\n",
               "line 4: unknown type \"float128\""},
        BadPly{"ListCountType",
               "ply\nformat ascii 1.0\nelement face 1\nproperty list float int idx\n",
               "line 4: list count type \"float\" is not an integer type"},
        BadPly{"OrphanProperty", "ply\nformat ascii 1.0\nproperty float x\n",
               "line 3: property before any element"},
        BadPly{"Keyword", "ply\nformat ascii 1.0\nvertex 3\n",
               "line 3: unknown header keyword \"vertex\""},
        BadPly{"NoVertex", "ply\nformat ascii 1.0\nelement face 0\nend_header\n",
               "line 1: the header declares no element vertex"},
        BadPly{"ListCoordinate",
               "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\n"
               "property float y\nproperty float z\nend_header\n",
               "line 3: element vertex lacks one of the scalar properties x, y and z"}),
    [](const auto& info) { return info.param.name; });

INSTANTIATE_TEST_SUITE_P(
    Ascii, BadPlyTest,
    ::testing::Values(
        BadPly{"NotANumber",
               "ply\nformat ascii 1.0\nelement vertex 2\n" + kXyz + "end_header\n1 2 3\n1 x 3\n",
               "line 9: vertex 1 property y: \"x\" is not a number"},
        BadPly{"TooFewValues",
               "ply\nformat ascii 1.0\nelement vertex 2\n" + kXyz + "end_header\n1 2 3\n1 2\n",
               "line 9: vertex 1 ends before property z"},
        BadPly{"TooManyValues",
               "ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz + "end_header\n1 2 3 4\n",
               "line 8: vertex 0 has 4 values, its properties 3"},
        BadPly{"Truncated",
               "ply\nformat ascii 1.0\nelement vertex 3\n" + kXyz + "end_header\n1 2 3\n",
               "line 9: the input ends at vertex 1 of 3"},
        BadPly{"TruncatedFaces",
               "ply\nformat ascii 1.0\nelement face 5\nproperty list uchar int i\n"
               "element vertex 1\n" +
                   kXyz + "end_header\n3 0 1 2\n",
               "line 11: the input ends in element face (item 1 of 5)"},
        BadPly{"LongList",
               "ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz +
                   "property list uchar int tags\nend_header\n1 2 3 9 1 2\n",
               "line 9: vertex 0 list tags has 9 items, the line fewer"}),
    [](const auto& info) { return info.param.name; });

INSTANTIATE_TEST_SUITE_P(
    Binary, BadPlyTest,
    ::testing::Values(
        BadPly{"LyingVertexCount",
               "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + kXyz + "end_header\n" +
                   std::string(24, '\0'),
               "offset 115: element vertex (line 3): 3 items of 12 bytes do not fit in the "
               "input's 139 bytes"},
        BadPly{"LyingFaceCount",
               "ply\nformat binary_little_endian 1.0\nelement face 1000\nproperty int a\n"
               "element vertex 1\n" +
                   kXyz + "end_header\n" + std::string(12, '\0'),
               "offset 148: element face (line 3): 1000 items of 4 bytes do not fit in the input"},
        BadPly{"LongList",
               "ply\nformat binary_little_endian 1.0\nelement face 1\n"
               "property list uint int a\nelement vertex 1\n" +
                   kXyz + "end_header\n" + std::string("\xff\xff\xff\x7f", 4) +
                   std::string(12, '\0'),
               "offset 155: list a of 2147483647 items runs past the end of the input"},
        BadPly{"NegativeList",
               "ply\nformat binary_little_endian 1.0\nelement face 1\n"
               "property list char int a\nelement vertex 1\n" +
                   kXyz + "end_header\n\xfe" + std::string(12, '\0'),
               "offset 155: list a has a count of -2"},
        BadPly{"TruncatedVertexWithList",
               "ply\nformat binary_little_endian 1.0\nelement vertex 2\n" + kXyz +
                   "property list uchar uchar t\nend_header\n" + std::string(13, '\0') +
                   std::string(3, '\0'),
               "offset 159: input ends"}),
    [](const auto& info) { return info.param.name; });

// --- Writer -----------------------------------------------------------------------------------

PointBlock RandomBlock(size_t n, uint32_t fields, std::mt19937* random) {
  PointBlock block;
  block.Reset(fields);
  std::uniform_real_distribution<double> coordinate(-1e5, 1e6);
  std::uniform_real_distribution<float> unit(0, 1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (size_t i = 0; i < n; ++i) {
    block.x.push_back(coordinate(*random));
    block.y.push_back(coordinate(*random));
    block.z.push_back(coordinate(*random) / 1000);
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

class PlyRoundTripTest : public ::testing::TestWithParam<Encoding> {};

TEST_P(PlyRoundTripTest, PointsComeBackExactly) {
  TempDir dir;
  const std::string path = dir.path() + "/cloud.ply";
  const uint32_t fields = kFieldIntensity | kFieldColor | kFieldClassification;
  std::mt19937 random(static_cast<int>(GetParam()));
  std::vector<PointBlock> blocks;
  for (size_t n : {700, 0, 1, 300}) blocks.push_back(RandomBlock(n, fields, &random));
  {
    PlyWriterOptions options;
    options.encoding = GetParam();
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPlyWriter(path, options);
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
    ASSERT_EQ(got.x[i], want.x[i]) << i;
    ASSERT_EQ(got.y[i], want.y[i]) << i;
    ASSERT_EQ(got.z[i], want.z[i]) << i;
    ASSERT_EQ(got.intensity[i], want.intensity[i]) << i;
    ASSERT_EQ(got.red[i], want.red[i]) << i;
    ASSERT_EQ(got.green[i], want.green[i]) << i;
    ASSERT_EQ(got.blue[i], want.blue[i]) << i;
    ASSERT_EQ(got.classification[i], want.classification[i]) << i;
  }
}

std::string EncodingName(const ::testing::TestParamInfo<Encoding>& info) {
  switch (info.param) {
    case Encoding::kAscii:
      return "Ascii";
    case Encoding::kBinaryLittleEndian:
      return "LittleEndian";
    case Encoding::kBinaryBigEndian:
      return "BigEndian";
  }
  return "";
}

INSTANTIATE_TEST_SUITE_P(Encodings, PlyRoundTripTest,
                         ::testing::Values(Encoding::kAscii, Encoding::kBinaryLittleEndian,
                                           Encoding::kBinaryBigEndian),
                         EncodingName);

TEST(PlyWriterTest, ScansAreWrittenInWorldCoordinatesWithTheFirstScansFields) {
  TempDir dir;
  const std::string path = dir.path() + "/world.ply";
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPlyWriter(path);
  ASSERT_TRUE(writer.ok()) << writer.status();
  std::vector<ScanInfo> scans(2);
  scans[0].fields = kFieldColor;
  scans[0].pose.translation = {10, 20, 30};
  scans[1].pose.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
  scans[1].pose.translation = {-5, 0, 1};
  PointBlock coloured;
  coloured.Reset(kFieldColor | kFieldIntensity);
  coloured.x = {1, 0};
  coloured.y = {0, 2};
  coloured.z = {0, 3};
  coloured.red = coloured.green = coloured.blue = {9, 10};
  coloured.intensity = {0.5, 0.5};
  PointBlock plain = coloured;
  plain.Reset(0);
  plain.x = {1};
  plain.y = {0};
  plain.z = {0};
  ASSERT_TRUE((*writer)->BeginScan(scans[0]).ok());
  ASSERT_TRUE((*writer)->Write(coloured).ok());
  ASSERT_TRUE((*writer)->BeginScan(scans[1]).ok());
  ASSERT_TRUE((*writer)->Write(plain).ok());
  ASSERT_TRUE((*writer)->Finish().ok());

  absl::StatusOr<Cloud> cloud = ReadFile(path);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->scan.fields, kFieldColor);  // the first scan's fields, not the block's
  const PointBlock& p = cloud->points;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p.x[0], 11);
  EXPECT_DOUBLE_EQ(p.y[1], 22);
  EXPECT_DOUBLE_EQ(p.z[1], 33);
  EXPECT_EQ(p.red[1], 10);
  EXPECT_NEAR(p.x[2], -5, 1e-12);
  EXPECT_NEAR(p.y[2], 1, 1e-12);
  EXPECT_DOUBLE_EQ(p.z[2], 1);
  EXPECT_EQ(p.red[2], 0);  // the second scan has no colour
}

TEST(PlyWriterTest, HeaderAndErrors) {
  TempDir dir;
  const std::string path = dir.path() + "/h.ply";
  absl::StatusOr<std::unique_ptr<PointWriter>> writer =
      OpenPlyWriter(path, {PlyWriterOptions::Encoding::kAscii});
  ASSERT_TRUE(writer.ok());
  PointBlock block;
  block.Reset(0);
  block.x = {1.25};
  block.y = {-2};
  block.z = {1e-7};
  EXPECT_EQ((*writer)->Write(block).code(), absl::StatusCode::kFailedPrecondition);
  ScanInfo scan;
  scan.name = "s";
  ASSERT_TRUE((*writer)->BeginScan(scan).ok());
  ASSERT_TRUE((*writer)->Write(block).ok());
  block.z = {NAN};
  EXPECT_THAT(std::string((*writer)->Write(block).message()),
              HasSubstr("scan 's' point 1: non-finite coordinate"));
  block.z.clear();
  EXPECT_EQ((*writer)->Write(block).code(), absl::StatusCode::kInvalidArgument);
  ASSERT_TRUE((*writer)->Finish().ok());
  EXPECT_EQ(Slurp(path),
            "ply\nformat ascii 1.0\ncomment written by scanforge\n"
            "element vertex 00000000000000000001\n"
            "property double x\nproperty double y\nproperty double z\nend_header\n"
            "1.25 -2 1e-07\n");
  EXPECT_EQ((*writer)->Finish().code(), absl::StatusCode::kFailedPrecondition);
}

TEST(PlyWriterTest, WithoutFinishNothingIsLeft) {
  TempDir dir;
  const std::string path = dir.path() + "/gone.ply";
  {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPlyWriter(path);
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->BeginScan(ScanInfo()).ok());
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  EXPECT_FALSE(OpenPlyWriter(dir.path() + "/missing/x.ply").ok());
}

// Every truncation of a written file fails, or for ascii at worst shortens the last number,
// and never crashes.
TEST(PlyWriterTest, TruncatedAtEveryOffset) {
  for (Encoding encoding : {Encoding::kAscii, Encoding::kBinaryBigEndian}) {
    TempDir dir;
    const std::string path = dir.path() + "/t.ply";
    std::mt19937 random(1);
    {
      absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPlyWriter(path, {encoding});
      ASSERT_TRUE(writer.ok());
      ScanInfo scan;
      scan.fields = kFieldColor | kFieldIntensity;
      ASSERT_TRUE((*writer)->BeginScan(scan).ok());
      ASSERT_TRUE((*writer)->Write(RandomBlock(5, scan.fields, &random)).ok());
      ASSERT_TRUE((*writer)->Finish().ok());
    }
    const std::string bytes = Slurp(path);
    const size_t last_line = bytes.rfind('\n', bytes.size() - 2) + 1;
    for (size_t size = 0; size < bytes.size(); ++size) {
      absl::StatusOr<Cloud> cloud = ReadText(bytes.substr(0, size));
      if (encoding == Encoding::kAscii && size > last_line) continue;
      ASSERT_FALSE(cloud.ok()) << size;
      EXPECT_THAT(std::string(cloud.status().message()), HasSubstr("test.ply: ")) << size;
    }
  }
}

}  // namespace
}  // namespace scanforge
