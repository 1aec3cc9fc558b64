#include "common/formats/xyz/xyz_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

struct Cloud {
  ScanInfo info;
  PointBlock points;
};

void Append(const PointBlock& from, PointBlock* to) {
  to->fields = from.fields;
  to->x.insert(to->x.end(), from.x.begin(), from.x.end());
  to->y.insert(to->y.end(), from.y.begin(), from.y.end());
  to->z.insert(to->z.end(), from.z.begin(), from.z.end());
  to->intensity.insert(to->intensity.end(), from.intensity.begin(), from.intensity.end());
  to->red.insert(to->red.end(), from.red.begin(), from.red.end());
  to->green.insert(to->green.end(), from.green.begin(), from.green.end());
  to->blue.insert(to->blue.end(), from.blue.begin(), from.blue.end());
}

absl::StatusOr<Cloud> ReadAll(const std::string& text, const XyzReaderOptions& options = {},
                              const std::string& name = "test.xyz", size_t block_size = 2) {
  absl::StatusOr<std::unique_ptr<PointReader>> reader =
      OpenXyzReader(MemorySource(text, name), options);
  if (!reader.ok()) return reader.status();
  absl::StatusOr<std::optional<ScanInfo>> info = (*reader)->NextScan();
  if (!info.ok()) return info.status();
  if (!*info) return absl::InternalError("no scan");
  Cloud cloud{**info, {}};
  cloud.points.Reset(cloud.info.fields);
  PointBlock block;
  while (true) {
    absl::StatusOr<size_t> n = (*reader)->Read(block_size, &block);
    if (!n.ok()) return n.status();
    if (*n == 0) break;
    EXPECT_EQ(block.fields, cloud.info.fields);
    Append(block, &cloud.points);
  }
  absl::StatusOr<std::optional<ScanInfo>> next = (*reader)->NextScan();
  EXPECT_TRUE(next.ok() && !next->has_value()) << "one scan per file";
  return cloud;
}

struct LayoutCase {
  int values;
  std::string separator;
};

// Names the case in test listings rather than dumping its bytes.
void PrintTo(const LayoutCase& c, std::ostream* os) {
  *os << c.values << " values, " << c.separator.size() << "-character separator";
}

class XyzLayoutTest : public ::testing::TestWithParam<LayoutCase> {};

TEST_P(XyzLayoutTest, ReadsEveryLayoutAndSeparator) {
  const LayoutCase& layout = GetParam();
  const bool intensity = layout.values == 4 || layout.values == 7;
  const bool color = layout.values >= 6;
  const std::vector<std::vector<std::string>> rows = {
      {"1.5", "-2.25", "3e2", "0.25", "10", "20", "30"},
      {"-0.0001", "1234567.8901", "-5", "1", "255", "0", "7"},
      {"0", "0", "0", "0", "0", "1", "2"}};
  std::string text;
  for (const std::vector<std::string>& row : rows) {
    std::vector<std::string> fields(row.begin(), row.begin() + 3);
    if (intensity) fields.push_back(row[3]);
    if (color) fields.insert(fields.end(), row.begin() + 4, row.end());
    absl::StrAppend(&text, absl::StrJoin(fields, layout.separator), "\n");
  }
  absl::StatusOr<Cloud> cloud = ReadAll(text);
  ASSERT_TRUE(cloud.ok()) << cloud.status() << "\n" << text;
  EXPECT_EQ(cloud->info.fields, (intensity ? kFieldIntensity : 0u) | (color ? kFieldColor : 0u));
  const PointBlock& p = cloud->points;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.x, (std::vector<double>{1.5, -0.0001, 0}));
  EXPECT_EQ(p.y, (std::vector<double>{-2.25, 1234567.8901, 0}));
  EXPECT_EQ(p.z, (std::vector<double>{300, -5, 0}));
  if (intensity) {
    EXPECT_EQ(p.intensity, (std::vector<float>{0.25f, 1, 0}));
  }
  if (color) {
    EXPECT_EQ(p.red, (std::vector<uint8_t>{10, 255, 0}));
    EXPECT_EQ(p.green, (std::vector<uint8_t>{20, 0, 1}));
    EXPECT_EQ(p.blue, (std::vector<uint8_t>{30, 7, 2}));
  }
}

std::vector<LayoutCase> AllLayouts() {
  std::vector<LayoutCase> cases;
  for (int values : {3, 4, 6, 7}) {
    for (const char* separator : {" ", "\t", "  \t ", ",", ";", ", ", " ; "}) {
      cases.push_back({values, separator});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(
    Layouts, XyzLayoutTest, ::testing::ValuesIn(AllLayouts()),
    [](const ::testing::TestParamInfo<LayoutCase>& info) {
      return absl::StrCat(
          info.param.values, "_",
          absl::StrReplaceAll(info.param.separator,
                              {{" ", "space"}, {"\t", "tab"}, {",", "comma"}, {";", "semicolon"}}));
    });

TEST(XyzReaderTest, PtsCountLineAndIntensityRange) {
  absl::StatusOr<Cloud> cloud =
      ReadAll("3\r\n1 2 3 -2048 10 20 30\r\n4 5 6 2047 1 2 3\r\n7 8 9 0 0 0 0\r\n", {},
              "/data/site/scan_07.pts");
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->info.name, "scan_07");
  EXPECT_EQ(cloud->info.point_count, 3u);
  EXPECT_TRUE(cloud->info.pose.IsIdentity());
  EXPECT_FALSE(cloud->info.origin.has_value());
  EXPECT_EQ(cloud->info.rows, 0);
  EXPECT_EQ(cloud->points.intensity, (std::vector<float>{0, 1, 2048.0f / 4095}));
  EXPECT_EQ(cloud->points.z, (std::vector<double>{3, 6, 9}));
}

TEST(XyzReaderTest, CommentsBlankLinesCrlfAndByteOrderMark) {
  absl::StatusOr<Cloud> cloud = ReadAll(
      "\xEF\xBB\xBF# exported by a tool\r\n// x y z\r\n\r\n1 2 3\r\n   # indented\r\n \t\r\n"
      "4 5 6\r\n// last");
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->points.x, (std::vector<double>{1, 4}));
  EXPECT_EQ(cloud->points.z, (std::vector<double>{3, 6}));

  // A count line may follow comments too.
  cloud = ReadAll("# pts\n2\n1 2 3\n4 5 6\n");
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->info.point_count, 2u);
}

TEST(XyzReaderTest, EmptyInputIsAnEmptyScan) {
  for (const char* text : {"", "# nothing\n", "0\n"}) {
    absl::StatusOr<Cloud> cloud = ReadAll(text);
    ASSERT_TRUE(cloud.ok()) << cloud.status();
    EXPECT_EQ(cloud->points.size(), 0u);
  }
}

TEST(XyzReaderTest, IntensityScaleFromTheFirstPoints) {
  struct Case {
    std::string text;
    XyzIntensity option;
    std::vector<float> expected;
  } cases[] = {
      {"1 1 1 0.5\n1 1 1 1\n", XyzIntensity::kAuto, {0.5f, 1}},
      {"1 1 1 51\n1 1 1 255\n", XyzIntensity::kAuto, {0.2f, 1}},
      {"1 1 1 0\n1 1 1 256\n", XyzIntensity::kAuto, {0, 256.0f / 65535}},
      {"1 1 1 -1\n1 1 1 100\n", XyzIntensity::kAuto, {2047.0f / 4095, 2148.0f / 4095}},
      {"1 1 1 0\n1 1 1 1\n", XyzIntensity::k8Bit, {0, 1.0f / 255}},
      {"1 1 1 65535\n", XyzIntensity::k16Bit, {1}},
      {"1 1 1 0\n", XyzIntensity::kPts, {2048.0f / 4095}},
      // A PTS file is PTS-scaled even when its values would fit [0, 1].
      {"1\n1 1 1 1\n", XyzIntensity::kAuto, {2049.0f / 4095}},
      {"1\n1 1 1 1\n", XyzIntensity::kUnit, {1}},
  };
  for (const Case& c : cases) {
    XyzReaderOptions options;
    options.intensity = c.option;
    absl::StatusOr<Cloud> cloud = ReadAll(c.text, options);
    ASSERT_TRUE(cloud.ok()) << cloud.status() << "\n" << c.text;
    ASSERT_EQ(cloud->points.intensity.size(), c.expected.size()) << c.text;
    for (size_t i = 0; i < c.expected.size(); ++i) {
      EXPECT_FLOAT_EQ(cloud->points.intensity[i], c.expected[i]) << c.text;
    }
  }
}

TEST(XyzReaderTest, IntensityPastTheProbedRangeIsALocatedError) {
  std::string text;
  for (int i = 0; i < kXyzIntensityProbe; ++i) text += "1 2 3 0.5\n";
  text += "1 2 3 200\n";
  absl::StatusOr<Cloud> cloud = ReadAll(text, {}, "test.xyz", 4096);
  ASSERT_FALSE(cloud.ok());
  EXPECT_THAT(cloud.status().message(),
              HasSubstr(absl::StrCat("test.xyz: line ", kXyzIntensityProbe + 1,
                                     ": intensity 200 is outside the [0, 1] range")));
}

TEST(XyzReaderTest, LayoutFromOptions) {
  XyzReaderOptions options;
  options.layout = XyzLayout::kXyzIntensity;
  absl::StatusOr<Cloud> cloud = ReadAll("1 2 3 1\n", options);
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->info.fields, kFieldIntensity);
  cloud = ReadAll("1 2 3 1\n4 5 6 7 8 9\n", options);
  ASSERT_FALSE(cloud.ok());
  EXPECT_THAT(cloud.status().message(),
              HasSubstr("line 2: 6 values, but points here are x y z i (as set in the options)"));
}

struct BadCase {
  const char* name;
  std::string text;
  int line;
  const char* message;
};

// Names the case in test listings rather than dumping its bytes.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class XyzBadInputTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(XyzBadInputTest, FailsNamingFileAndLine) {
  const BadCase& bad = GetParam();
  absl::StatusOr<Cloud> cloud = ReadAll(bad.text);
  ASSERT_FALSE(cloud.ok()) << bad.name;
  EXPECT_THAT(cloud.status().message(), HasSubstr(absl::StrCat("test.xyz: line ", bad.line, ": ")));
  EXPECT_THAT(cloud.status().message(), HasSubstr(bad.message));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, XyzBadInputTest,
    ::testing::Values(
        BadCase{"two values", "# c\n1 2\n", 2, "2 values; a point is x y z [i] [r g b]"},
        BadCase{"five values", "1 2 3 4 5\n", 1, "5 values"},
        BadCase{"eight values", "1 2 3 4 5 6 7 8\n", 1, "more than 7 values"},
        BadCase{"changed count", "1 2 3\n4 5 6\n\n7 8 9 1\n", 4,
                "4 values, but points here are x y z (as on line 1)"},
        BadCase{"nan", "1 2 3\nnan 5 6\n", 2, "NaN or infinite"},
        BadCase{"inf", "1 2 3 0.5\n4 5 6 inf\n", 2, "NaN or infinite"},
        BadCase{"word", "1 2 3\n4 five 6\n", 2, "'five' is not a number"},
        BadCase{"glued", "1 2 3\n4 5 6x\n", 2, "'6x' is not a number"},
        BadCase{"empty field", "1,2,3\n4,,6\n", 2, "an empty field between ','"},
        BadCase{"trailing separator", "1;2;3\n4;5;6;\n", 2, "an empty field between ';'"},
        BadCase{"decimal comma", "1,5;2,5;3,5\n", 1, "'1,5' is not a number"},
        BadCase{"mixed separators", "1,2,3\n4 5 6\n", 2, "no ',' after '4'"},
        BadCase{"colour range", "1 2 3 10 20 30\n1 2 3 10 300 30\n", 2, "colour 300"},
        BadCase{"colour fraction", "1 2 3 10 20 30.5\n", 1, "colour 30.5"},
        BadCase{"bad count line", "12.5\n1 2 3\n", 1, "neither a point nor a PTS count"},
        BadCase{"negative count line", "-3\n1 2 3\n", 1, "neither a point nor a PTS count"},
        BadCase{"pts short", "3\n1 2 3\n4 5 6\n", 4,
                "input ends after 2 of the 3 points the count line (line 1) declares"},
        BadCase{"pts long", "# c\n1\n1 2 3\n4 5 6\n", 4,
                "more points than the 1 the count line (line 2) declares"},
        BadCase{"pts intensity range", "1\n1 2 3 3000\n", 2,
                "intensity 3000 is outside the PTS [-2048, 2047] range"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      return absl::StrReplaceAll(info.param.name, {{" ", "_"}});
    });

}  // namespace
}  // namespace scanforge
