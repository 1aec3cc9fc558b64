#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/formats/las/las_reader.h"
#include "common/formats/las/las_writer.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/formats/testing/single_cloud.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

const std::string kData = std::string(SCANFORGE_SHARED_DATA) + "/las/";

absl::StatusOr<Cloud> ReadAll(std::unique_ptr<ByteSource> source, size_t block_size = 1000) {
  return ReadSingleCloud(OpenLasReader(std::move(source)), block_size);
}

absl::StatusOr<Cloud> ReadFile(const std::string& path) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return source.status();
  return ReadAll(*std::move(source));
}

absl::StatusOr<Cloud> ReadBytes(std::string bytes) {
  return ReadAll(MemorySource(std::move(bytes), "test.las"));
}

template <typename T>
T Get(const std::string& bytes, size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

template <typename T>
void Put(std::string* bytes, size_t offset, T value) {
  std::memcpy(bytes->data() + offset, &value, sizeof(T));
}

// --- Real files written by libLAS 1.8.0 --------------------------------------------------------

struct RealFile {
  std::string name;
  uint64_t count;
  // Point bounds and the first point, decoded by hand from the bytes (xxd) independently of
  // the reader. The header bounds of these potree tiles are the octree node's box, which
  // contains the points but is larger, so they are checked as a container.
  double min[3], max[3];
  double header_min[3], header_max[3];
  double first[3];
  uint16_t first_intensity;
  uint8_t first_rgb[3];
};

class RealLasTest : public ::testing::TestWithParam<RealFile> {};

TEST_P(RealLasTest, CountsBoundsAndColoursMatchTheBytes) {
  const RealFile& want = GetParam();
  absl::StatusOr<Cloud> cloud = ReadFile(kData + want.name + ".las");
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->scan.name, want.name);
  ASSERT_TRUE(cloud->scan.point_count.has_value());
  EXPECT_EQ(*cloud->scan.point_count, want.count);
  EXPECT_TRUE(cloud->scan.pose.IsIdentity());
  EXPECT_FALSE(cloud->scan.origin.has_value());
  EXPECT_EQ(cloud->scan.fields, kFieldIntensity | kFieldColor | kFieldClassification);
  const PointBlock& p = cloud->points;
  ASSERT_EQ(p.size(), want.count);

  const double scale = 0.001;
  const std::vector<double>* axes[] = {&p.x, &p.y, &p.z};
  for (int a = 0; a < 3; ++a) {
    const auto [lo, hi] = std::minmax_element(axes[a]->begin(), axes[a]->end());
    EXPECT_NEAR(*lo, want.min[a], scale / 2) << "axis " << a;
    EXPECT_NEAR(*hi, want.max[a], scale / 2) << "axis " << a;
    EXPECT_GE(*lo, want.header_min[a] - scale) << "axis " << a;
    EXPECT_LE(*hi, want.header_max[a] + scale) << "axis " << a;
  }
  EXPECT_NEAR(p.x[0], want.first[0], 1e-9);
  EXPECT_NEAR(p.y[0], want.first[1], 1e-9);
  EXPECT_NEAR(p.z[0], want.first[2], 1e-9);
  EXPECT_FLOAT_EQ(p.intensity[0], want.first_intensity / 65535.0f);
  EXPECT_EQ(p.red[0], want.first_rgb[0]);
  EXPECT_EQ(p.green[0], want.first_rgb[1]);
  EXPECT_EQ(p.blue[0], want.first_rgb[2]);

  // Colour is really there: many distinct values, not a constant.
  std::vector<bool> seen(256);
  for (uint8_t r : p.red) seen[r] = true;
  EXPECT_GT(std::count(seen.begin(), seen.end(), true), 50);
  for (uint8_t c : p.classification) EXPECT_EQ(c, 0);  // libLAS wrote "never classified"
}

INSTANTIATE_TEST_SUITE_P(Potree, RealLasTest,
                         ::testing::Values(RealFile{"r",
                                                    5202,
                                                    {-4.976, 1.054, -3.433},
                                                    {-0.789, 6.719, 1.104},
                                                    {-4.9854, 1.0366, -3.4494},
                                                    {0.7023, 6.7243, 2.2383},
                                                    {-2.544, 2.878, 0.882},
                                                    50629,
                                                    {0xc1, 0xc6, 0xce}},
                                           RealFile{"r07",
                                                    8102,
                                                    {-3.563, 2.648, -2.027},
                                                    {-2.142, 3.880, -0.606},
                                                    {-3.563475, 2.458525, -2.027475},
                                                    {-2.14155, 3.88045, -0.60555},
                                                    {-2.410, 3.281, -0.609},
                                                    28784,
                                                    {0x74, 0x6f, 0x6d}},
                                           RealFile{"r16",
                                                    8450,
                                                    {-3.563, 2.459, -0.605},
                                                    {-2.142, 3.880, 0.816},
                                                    {-3.563475, 2.458525, -0.60555},
                                                    {-2.14155, 3.88045, 0.816375},
                                                    {-2.424, 2.914, 0.731},
                                                    47031,
                                                    {0xb2, 0xb8, 0xc3}}),
                         [](const auto& info) { return info.param.name; });

// The header fields as read with xxd (e.g. `xxd -s 94 -l 17 r.las`: e300 e300 0000 0000 0000
// 021a 0052 1400 00), asserted on the raw bytes so that a reader bug cannot hide in both sides.
TEST(RealLasHeaderTest, HandCheckedBytes) {
  struct Expect {
    std::string file;
    uint32_t count;
  };
  for (const Expect& e :
       {Expect{"r.las", 5202}, Expect{"r07.las", 8102}, Expect{"r16.las", 8450}}) {
    const std::string bytes = Slurp(kData + e.file);
    ASSERT_GE(bytes.size(), 227u) << e.file;
    EXPECT_EQ(bytes.substr(0, 4), "LASF");
    EXPECT_EQ(bytes[24], 1);
    EXPECT_EQ(bytes[25], 2);
    EXPECT_EQ(Get<uint16_t>(bytes, 94), 227);   // header size
    EXPECT_EQ(Get<uint32_t>(bytes, 96), 227u);  // offset to point data: no VLRs
    EXPECT_EQ(Get<uint32_t>(bytes, 100), 0u);
    EXPECT_EQ(bytes[104], 2);                  // point format 2
    EXPECT_EQ(Get<uint16_t>(bytes, 105), 26);  // record length
    EXPECT_EQ(Get<uint32_t>(bytes, 107), e.count);
    EXPECT_EQ(Get<double>(bytes, 131), 0.001);
    // Nothing after the records: the count and the file size agree.
    EXPECT_EQ(bytes.size(), 227u + 26u * e.count) << e.file;
  }
}

// --- Hand-built files: reader features -----------------------------------------------------

// LAS bytes built from the specification's tables, independently of the writer.
class LasBuilder {
 public:
  LasBuilder(int minor, int format, int record_length, int vlr_bytes = 0)
      : minor_(minor), format_(format), record_length_(record_length), vlr_bytes_(vlr_bytes) {}

  void Add(int32_t x, int32_t y, int32_t z, uint16_t intensity, uint8_t classification,
           uint16_t r = 0, uint16_t g = 0, uint16_t b = 0) {
    std::string record(record_length_, '\x5a');  // extra bytes: noise the reader must skip
    std::memset(record.data(), 0, BaseSize());
    Put(&record, 0, x);
    Put(&record, 4, y);
    Put(&record, 8, z);
    Put(&record, 12, intensity);
    record[format_ >= 6 ? 16 : 15] = static_cast<char>(classification);
    if (format_ < 6) record[15] |= '\xe0';  // synthetic/key-point/withheld flags, not class bits
    const int rgb = RgbOffset();
    if (rgb >= 0) {
      Put(&record, rgb, r);
      Put(&record, rgb + 2, g);
      Put(&record, rgb + 4, b);
    }
    records_ += record;
    ++count_;
  }

  std::string Build(double scale = 0.01, double offset = 100) const {
    const int header_size = minor_ >= 4 ? 375 : minor_ == 3 ? 235 : 227;
    std::string bytes(header_size + vlr_bytes_, '\0');
    std::memcpy(bytes.data(), "LASF", 4);
    bytes[24] = 1;
    bytes[25] = static_cast<char>(minor_);
    Put<uint16_t>(&bytes, 94, header_size);
    Put<uint32_t>(&bytes, 96, header_size + vlr_bytes_);
    bytes[104] = static_cast<char>(format_);
    Put<uint16_t>(&bytes, 105, record_length_);
    if (format_ < 6) Put<uint32_t>(&bytes, 107, count_);
    for (int a = 0; a < 3; ++a) {
      Put<double>(&bytes, 131 + 8 * a, scale);
      Put<double>(&bytes, 155 + 8 * a, offset);
    }
    if (minor_ >= 4) Put<uint64_t>(&bytes, 247, count_);
    return bytes + records_;
  }

 private:
  int BaseSize() const {
    static constexpr int kSizes[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
    return kSizes[format_];
  }
  int RgbOffset() const {
    static constexpr int kRgb[] = {-1, -1, 20, 28, -1, 28, -1, 30, 30, -1, 30};
    return kRgb[format_];
  }

  int minor_, format_, record_length_, vlr_bytes_;
  uint32_t count_ = 0;
  std::string records_;
};

TEST(LasReaderTest, SkipsExtraBytesAndVlrs) {
  LasBuilder las(2, 2, 26 + 9, /*vlr_bytes=*/54 + 20);
  las.Add(100, -200, 300, 65535, 2, 1000, 2000, 65535);
  las.Add(-5, 7, 0, 0, 31, 256, 0, 512);
  absl::StatusOr<Cloud> cloud = ReadBytes(las.Build());
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  const PointBlock& p = cloud->points;
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p.x[0], 101);
  EXPECT_DOUBLE_EQ(p.y[0], 98);
  EXPECT_DOUBLE_EQ(p.z[0], 103);
  EXPECT_DOUBLE_EQ(p.x[1], 99.95);
  EXPECT_FLOAT_EQ(p.intensity[0], 1.0f);
  EXPECT_FLOAT_EQ(p.intensity[1], 0.0f);
  EXPECT_EQ(p.classification[0], 2);  // low 5 bits only
  EXPECT_EQ(p.classification[1], 31);
  EXPECT_EQ(p.red[0], 1000 >> 8);  // 16-bit values: high byte
  EXPECT_EQ(p.blue[0], 255);
  EXPECT_EQ(p.red[1], 1);
  EXPECT_EQ(cloud->scan.name, "test");
}

TEST(LasReaderTest, ColoursThatNeverExceed255AreEightBit) {
  LasBuilder las(2, 3, 34);
  las.Add(0, 0, 0, 0, 1, 255, 128, 0);
  las.Add(1, 1, 1, 0, 1, 10, 20, 30);
  absl::StatusOr<Cloud> eight = ReadBytes(las.Build());
  ASSERT_TRUE(eight.ok()) << eight.status();
  EXPECT_EQ(eight->points.red[0], 255);
  EXPECT_EQ(eight->points.green[0], 128);
  EXPECT_EQ(eight->points.blue[1], 30);

  las.Add(2, 2, 2, 0, 1, 256, 0, 0);  // one value above 255 makes the file 16-bit
  absl::StatusOr<Cloud> sixteen = ReadBytes(las.Build());
  ASSERT_TRUE(sixteen.ok()) << sixteen.status();
  EXPECT_EQ(sixteen->points.red[0], 0);
  EXPECT_EQ(sixteen->points.red[2], 1);
}

TEST(LasReaderTest, Las14FormatsUseTheFullClassByteAnd64BitCount) {
  LasBuilder las(4, 8, 38 + 3);
  las.Add(1, 2, 3, 32768, 200, 65535, 0, 32768);
  las.Add(4, 5, 6, 1, 2);
  const std::string bytes = las.Build(0.001, 0);
  ASSERT_EQ(Get<uint32_t>(bytes, 107), 0u);  // legacy count 0, as 1.4 asks for format 8
  absl::StatusOr<Cloud> cloud = ReadBytes(bytes);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  ASSERT_EQ(cloud->points.size(), 2u);
  EXPECT_EQ(*cloud->scan.point_count, 2u);
  EXPECT_EQ(cloud->points.classification[0], 200);
  EXPECT_EQ(cloud->points.classification[1], 2);
  EXPECT_EQ(cloud->points.red[0], 255);
  EXPECT_EQ(cloud->points.blue[0], 128);
  EXPECT_DOUBLE_EQ(cloud->points.z[1], 0.006);
}

TEST(LasReaderTest, Las14WithOnlyTheLegacyCount) {
  LasBuilder las(4, 1, 28);
  las.Add(1, 2, 3, 0, 0);
  std::string bytes = las.Build();
  Put<uint32_t>(&bytes, 107, 1);
  Put<uint64_t>(&bytes, 247, 0);
  absl::StatusOr<Cloud> cloud = ReadBytes(bytes);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->points.size(), 1u);
}

TEST(LasReaderTest, WaveformFormatsReadTheirPointPart) {
  for (int format : {4, 5, 9, 10}) {
    LasBuilder las(4, format, format == 4 ? 57 : format == 5 ? 63 : format == 9 ? 59 : 67);
    las.Add(7, 8, 9, 100, 6, 1000, 1000, 1000);
    absl::StatusOr<Cloud> cloud = ReadBytes(las.Build(1, 0));
    ASSERT_TRUE(cloud.ok()) << format << ": " << cloud.status();
    ASSERT_EQ(cloud->points.size(), 1u);
    EXPECT_DOUBLE_EQ(cloud->points.z[0], 9);
    EXPECT_EQ(cloud->points.classification[0], 6);
    EXPECT_EQ(cloud->points.has(kFieldColor), format == 5 || format == 10);
  }
}

TEST(LasReaderTest, EmptyFile) {
  LasBuilder las(2, 0, 20);
  absl::StatusOr<Cloud> cloud = ReadBytes(las.Build());
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->points.size(), 0u);
  EXPECT_EQ(*cloud->scan.point_count, 0u);
}

TEST(LasReaderTest, ReadBeforeNextScanFails) {
  LasBuilder las(2, 0, 20);
  absl::StatusOr<std::unique_ptr<PointReader>> reader =
      OpenLasReader(MemorySource(las.Build(), "x.las"));
  ASSERT_TRUE(reader.ok());
  PointBlock block;
  EXPECT_EQ((*reader)->Read(10, &block).status().code(), absl::StatusCode::kFailedPrecondition);
}

// The fuzzer's seeds (tests/formats/las/seeds, built by hand from the specification's
// tables) are valid files, so that its mutations start from something the reader accepts.
TEST(LasReaderTest, FuzzSeedsAreValid) {
  for (const char* seed : {"format0.las", "format3_extra_bytes.las", "format8_las14.las"}) {
    absl::StatusOr<Cloud> cloud = ReadFile(std::string(SCANFORGE_LAS_SEEDS) + "/" + seed);
    ASSERT_TRUE(cloud.ok()) << seed << ": " << cloud.status();
    EXPECT_EQ(cloud->points.size(), 6u) << seed;
    EXPECT_DOUBLE_EQ(cloud->points.x[1], 999.87) << seed;
  }
}

// --- Corrupt headers: located errors ------------------------------------------------------------

struct Corruption {
  std::string name;
  std::function<void(std::string*)> damage;
  std::string want;  // in the message, after the file name
};

class CorruptLasTest : public ::testing::TestWithParam<Corruption> {};

TEST_P(CorruptLasTest, LocatedError) {
  LasBuilder las(4, 7, 36);
  for (int i = 0; i < 10; ++i) las.Add(i, i, i, 0, 0);
  std::string bytes = las.Build();
  GetParam().damage(&bytes);
  absl::StatusOr<Cloud> cloud = ReadBytes(bytes);
  ASSERT_FALSE(cloud.ok());
  EXPECT_THAT(std::string(cloud.status().message()), HasSubstr("test.las: "));
  EXPECT_THAT(std::string(cloud.status().message()), HasSubstr(GetParam().want));
}

INSTANTIATE_TEST_SUITE_P(
    Header, CorruptLasTest,
    ::testing::Values(
        Corruption{"Signature", [](std::string* b) { (*b)[0] = 'X'; }, "offset 0 (file signature)"},
        Corruption{"Empty", [](std::string* b) { b->clear(); }, "offset 0 (file signature)"},
        Corruption{"ShortHeader", [](std::string* b) { b->resize(100); },
                   "the file ends inside the 227-byte LAS header"},
        Corruption{"Version", [](std::string* b) { (*b)[24] = 2; }, "offset 24 (version)"},
        Corruption{"MinorVersion", [](std::string* b) { (*b)[25] = 5; }, "offset 24 (version)"},
        Corruption{"HeaderSize", [](std::string* b) { Put<uint16_t>(b, 94, 227); },
                   "offset 94 (header size): 227 is smaller than the 375 bytes"},
        Corruption{"PointOffset", [](std::string* b) { Put<uint32_t>(b, 96, 100000); },
                   "offset 96 (offset to point data)"},
        Corruption{"UnknownFormat", [](std::string* b) { (*b)[104] = 11; },
                   "offset 104 (point data format): unknown format 11"},
        Corruption{"Laz", [](std::string* b) { (*b)[104] = static_cast<char>(0x87); },
                   "offset 104 (point data format): 135 marks LAZ"},
        Corruption{"RecordLength", [](std::string* b) { Put<uint16_t>(b, 105, 30); },
                   "offset 105 (point data record length): 30 bytes is shorter than the 36"},
        Corruption{"LyingCount", [](std::string* b) { Put<uint64_t>(b, 247, 11); },
                   "offset 247 (number of point records): 11 records"},
        Corruption{"HugeCount", [](std::string* b) { Put<uint64_t>(b, 247, ~0ull); },
                   "offset 247 (number of point records)"},
        Corruption{"TruncatedRecords", [](std::string* b) { b->resize(b->size() - 1); },
                   "offset 247 (number of point records): 10 records of 36 bytes"},
        Corruption{"ZeroScale", [](std::string* b) { Put<double>(b, 139, 0.0); },
                   "offset 139 (y scale factor): 0 is not a usable scale"},
        Corruption{"NanScale", [](std::string* b) { Put<double>(b, 147, std::nan("")); },
                   "offset 147 (z scale factor)"},
        Corruption{"InfiniteAfterScaling", [](std::string* b) { Put<double>(b, 131, 1e308); },
                   "offset 131 (x scale factor): 1e+308 with offset 100 scales records to "
                   "non-finite coordinates"},
        Corruption{"InfOffset", [](std::string* b) { Put<double>(b, 163, INFINITY); },
                   "offset 163 (y offset)"}),
    [](const auto& info) { return info.param.name; });

TEST(CorruptLasTest, LegacyLyingCount) {
  LasBuilder las(2, 0, 20);
  las.Add(1, 1, 1, 0, 0);
  std::string bytes = las.Build();
  Put<uint32_t>(&bytes, 107, 2);
  absl::StatusOr<Cloud> cloud = ReadBytes(bytes);
  ASSERT_FALSE(cloud.ok());
  EXPECT_THAT(std::string(cloud.status().message()),
              HasSubstr("offset 107 (number of point records): 2 records of 20 bytes from "
                        "offset 227 do not fit in the file's 247 bytes"));
}

// Every truncation of a written file fails with an error naming the input, never crashes.
TEST(CorruptLasTest, TruncatedAtEveryOffset) {
  TempDir dir;
  const std::string path = dir.path() + "/t.las";
  {
    LasWriterOptions options;
    options.point_format = 8;
    options.minor_version = 4;
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenLasWriter(path, options);
    ASSERT_TRUE(writer.ok()) << writer.status();
    ASSERT_TRUE((*writer)->BeginScan(ScanInfo()).ok());
    PointBlock block;
    block.Reset(0);
    for (int i = 0; i < 20; ++i) {
      block.x.push_back(i);
      block.y.push_back(-i);
      block.z.push_back(i * 0.5);
    }
    ASSERT_TRUE((*writer)->Write(block).ok());
    ASSERT_TRUE((*writer)->Finish().ok());
  }
  const std::string bytes = Slurp(path);
  ASSERT_TRUE(ReadBytes(bytes).ok());
  for (size_t size = 0; size < bytes.size(); ++size) {
    absl::StatusOr<Cloud> cloud = ReadBytes(bytes.substr(0, size));
    ASSERT_FALSE(cloud.ok()) << size;
    EXPECT_THAT(std::string(cloud.status().message()), HasSubstr("test.las: offset ")) << size;
  }
}

// --- Writer -----------------------------------------------------------------------------------

PointBlock RandomBlock(size_t n, uint32_t fields, int max_class, std::mt19937* random) {
  PointBlock block;
  block.Reset(fields);
  std::uniform_real_distribution<double> coordinate(-500, 1500);
  std::uniform_int_distribution<int> byte(0, 255), cls(0, max_class), step(0, 65535);
  for (size_t i = 0; i < n; ++i) {
    block.x.push_back(coordinate(*random));
    block.y.push_back(coordinate(*random));
    block.z.push_back(coordinate(*random) / 10);
    if (block.has(kFieldIntensity)) block.intensity.push_back(step(*random) / 65535.0f);
    if (block.has(kFieldColor)) {
      block.red.push_back(byte(*random));
      block.green.push_back(byte(*random));
      block.blue.push_back(byte(*random));
    }
    if (block.has(kFieldClassification)) block.classification.push_back(cls(*random));
  }
  return block;
}

struct Version {
  int format;
  int minor;
};

class LasRoundTripTest : public ::testing::TestWithParam<Version> {};

TEST_P(LasRoundTripTest, PointsComeBackWithinScale) {
  const Version version = GetParam();
  const bool rgb = version.format == 2 || version.format == 3 || version.format >= 7;
  TempDir dir;
  const std::string path = dir.path() + "/cloud.las";
  LasWriterOptions options;
  options.point_format = version.format;
  options.minor_version = version.minor;
  options.scale = 0.001;
  std::mt19937 random(version.format * 10 + version.minor);
  const uint32_t fields = kFieldIntensity | kFieldColor | kFieldClassification;
  std::vector<PointBlock> blocks;
  for (size_t n : {1000, 1, 0, 2345}) {
    blocks.push_back(RandomBlock(n, fields, version.format >= 6 ? 255 : 31, &random));
  }
  {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenLasWriter(path, options);
    ASSERT_TRUE(writer.ok()) << writer.status();
    ScanInfo scan;
    scan.name = "s";
    scan.fields = fields;
    ASSERT_TRUE((*writer)->BeginScan(scan).ok());
    for (const PointBlock& block : blocks) ASSERT_TRUE((*writer)->Write(block).ok());
    ASSERT_FALSE(std::filesystem::exists(path)) << "only the .partial exists before Finish";
    ASSERT_TRUE(std::filesystem::exists(path + ".partial"));
    ASSERT_TRUE((*writer)->Finish().ok());
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
    EXPECT_EQ((*writer)->Write(blocks[0]).code(), absl::StatusCode::kFailedPrecondition);
  }
  PointBlock want;
  want.Reset(fields);
  for (const PointBlock& block : blocks) AppendPoints(block, &want);

  absl::StatusOr<Cloud> cloud = ReadFile(path);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  const PointBlock& got = cloud->points;
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(cloud->scan.name, "cloud");
  EXPECT_EQ(got.has(kFieldColor), rgb);
  for (size_t i = 0; i < want.size(); ++i) {
    ASSERT_NEAR(got.x[i], want.x[i], options.scale / 2 + 1e-9) << i;
    ASSERT_NEAR(got.y[i], want.y[i], options.scale / 2 + 1e-9) << i;
    ASSERT_NEAR(got.z[i], want.z[i], options.scale / 2 + 1e-9) << i;
    ASSERT_FLOAT_EQ(got.intensity[i], want.intensity[i]) << i;
    ASSERT_EQ(got.classification[i], want.classification[i]) << i;
    if (rgb) {
      ASSERT_EQ(got.red[i], want.red[i]) << i;
      ASSERT_EQ(got.green[i], want.green[i]) << i;
      ASSERT_EQ(got.blue[i], want.blue[i]) << i;
    }
  }

  // The header written at Finish: version, format, counts (all return 1), bounds.
  const std::string bytes = Slurp(path);
  const int header_size = version.minor == 4 ? 375 : version.minor == 3 ? 235 : 227;
  EXPECT_EQ(bytes[25], version.minor);
  EXPECT_EQ(Get<uint16_t>(bytes, 94), header_size);
  EXPECT_EQ(Get<uint32_t>(bytes, 96), static_cast<uint32_t>(header_size));
  EXPECT_EQ(bytes[104], version.format);
  const uint32_t legacy = version.format < 6 ? static_cast<uint32_t>(want.size()) : 0;
  EXPECT_EQ(Get<uint32_t>(bytes, 107), legacy);
  EXPECT_EQ(Get<uint32_t>(bytes, 111), legacy);
  EXPECT_EQ(Get<uint32_t>(bytes, 115), 0u);
  if (version.minor == 4) {
    EXPECT_EQ(Get<uint64_t>(bytes, 247), want.size());
    EXPECT_EQ(Get<uint64_t>(bytes, 255), want.size());
    EXPECT_EQ(Get<uint64_t>(bytes, 263), 0u);
  }
  const std::vector<double>* axes[] = {&got.x, &got.y, &got.z};
  for (int a = 0; a < 3; ++a) {
    const auto [lo, hi] = std::minmax_element(axes[a]->begin(), axes[a]->end());
    EXPECT_DOUBLE_EQ(Get<double>(bytes, 179 + 16 * a), *hi) << a;
    EXPECT_DOUBLE_EQ(Get<double>(bytes, 187 + 16 * a), *lo) << a;
  }
  EXPECT_EQ(bytes.size(), header_size + want.size() * (Get<uint16_t>(bytes, 105)));
}

INSTANTIATE_TEST_SUITE_P(Formats, LasRoundTripTest,
                         ::testing::Values(Version{0, 2}, Version{1, 2}, Version{2, 2},
                                           Version{3, 2}, Version{3, 3}, Version{0, 4},
                                           Version{3, 4}, Version{6, 4}, Version{7, 4},
                                           Version{8, 4}),
                         [](const auto& info) {
                           return "Format" + std::to_string(info.param.format) + "Las1" +
                                  std::to_string(info.param.minor);
                         });

TEST(LasWriterTest, ScansAreWrittenInWorldCoordinates) {
  TempDir dir;
  const std::string path = dir.path() + "/world.las";
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenLasWriter(path);
  ASSERT_TRUE(writer.ok()) << writer.status();
  std::vector<ScanInfo> scans(2);
  scans[0].pose.translation = {10, 20, 30};
  scans[1].pose.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
  scans[1].pose.translation = {-5, 0, 1};
  PointBlock block;
  block.Reset(0);
  block.x = {1, 0};
  block.y = {0, 2};
  block.z = {0, 3};
  std::vector<Eigen::Vector3d> want;
  for (const ScanInfo& scan : scans) {
    ASSERT_TRUE((*writer)->BeginScan(scan).ok());
    ASSERT_TRUE((*writer)->Write(block).ok());
    for (size_t i = 0; i < block.size(); ++i) {
      want.push_back(scan.pose.Apply({block.x[i], block.y[i], block.z[i]}));
    }
  }
  ASSERT_TRUE((*writer)->Finish().ok());
  absl::StatusOr<Cloud> cloud = ReadFile(path);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  ASSERT_EQ(cloud->points.size(), 4u);
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(cloud->points.x[i], want[i].x(), 1e-4) << i;
    EXPECT_NEAR(cloud->points.y[i], want[i].y(), 1e-4) << i;
    EXPECT_NEAR(cloud->points.z[i], want[i].z(), 1e-4) << i;
  }
  EXPECT_NEAR(cloud->points.x[2], -5, 1e-4);  // (1, 0, 0) turned to (0, 1, 0), then moved
  EXPECT_NEAR(cloud->points.y[2], 1, 1e-4);
}

TEST(LasWriterTest, WithoutFinishNothingIsLeft) {
  TempDir dir;
  const std::string path = dir.path() + "/gone.las";
  {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenLasWriter(path);
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->BeginScan(ScanInfo()).ok());
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST(LasWriterTest, EmptyFileIsValid) {
  TempDir dir;
  const std::string path = dir.path() + "/empty.las";
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenLasWriter(path);
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE((*writer)->Finish().ok());
  absl::StatusOr<Cloud> cloud = ReadFile(path);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->points.size(), 0u);
}

TEST(LasWriterTest, RejectsOptionsItCannotWrite) {
  TempDir dir;
  const std::string path = dir.path() + "/x.las";
  for (const LasWriterOptions& options :
       {LasWriterOptions{4, 2, 0.01}, LasWriterOptions{9, 4, 0.01}, LasWriterOptions{6, 2, 0.01},
        LasWriterOptions{3, 1, 0.01}, LasWriterOptions{3, 5, 0.01}, LasWriterOptions{3, 2, 0},
        LasWriterOptions{3, 2, -1}}) {
    EXPECT_EQ(OpenLasWriter(path, options).status().code(), absl::StatusCode::kInvalidArgument)
        << options.point_format << " " << options.minor_version << " " << options.scale;
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  EXPECT_FALSE(OpenLasWriter(dir.path() + "/missing/x.las").ok());
}

TEST(LasWriterTest, RejectsPointsItCannotStore) {
  TempDir dir;
  struct Case {
    double x;
    uint8_t classification;
    int format;
    std::string want;
  };
  for (const Case& c : {Case{1e9, 0, 3, "coordinate 1e+09 lies beyond the 32-bit range"},
                        Case{NAN, 0, 3, "non-finite coordinate"},
                        Case{0, 40, 3, "class 40 needs point format 6-8"}}) {
    LasWriterOptions options;
    options.point_format = c.format;
    absl::StatusOr<std::unique_ptr<PointWriter>> writer =
        OpenLasWriter(dir.path() + "/bad.las", options);
    ASSERT_TRUE(writer.ok());
    EXPECT_EQ((*writer)->Write(PointBlock()).code(), absl::StatusCode::kFailedPrecondition);
    ScanInfo scan;
    scan.name = "bad";
    ASSERT_TRUE((*writer)->BeginScan(scan).ok());
    PointBlock block;
    block.Reset(kFieldClassification);
    block.x = {0, c.x};
    block.y = {0, 0};
    block.z = {0, 0};
    block.classification = {0, c.classification};
    const absl::Status status = (*writer)->Write(block);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(std::string(status.message()), HasSubstr("scan 'bad' point 1: " + c.want));
  }
  // Classes above 31 are fine in the 1.4 formats; class 2 (ground) in any.
  LasWriterOptions options;
  options.point_format = 6;
  options.minor_version = 4;
  absl::StatusOr<std::unique_ptr<PointWriter>> writer =
      OpenLasWriter(dir.path() + "/ok.las", options);
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE((*writer)->BeginScan(ScanInfo()).ok());
  PointBlock block;
  block.Reset(kFieldClassification);
  block.x = block.y = block.z = {0, 1};
  block.classification = {40, 2};
  EXPECT_TRUE((*writer)->Write(block).ok());
  block.classification.pop_back();
  EXPECT_EQ((*writer)->Write(block).code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace scanforge
