#include "common/formats/ptx/ptx_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

struct Scan {
  ScanInfo info;
  PointBlock points;  // all of the scan's blocks, appended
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
  to->row.insert(to->row.end(), from.row.begin(), from.row.end());
  to->column.insert(to->column.end(), from.column.begin(), from.column.end());
}

absl::StatusOr<std::vector<Scan>> ReadAll(const std::string& text, size_t block_size = 1000) {
  absl::StatusOr<std::unique_ptr<PointReader>> reader =
      OpenPtxReader(MemorySource(text, "test.ptx"));
  if (!reader.ok()) return reader.status();
  std::vector<Scan> scans;
  while (true) {
    absl::StatusOr<std::optional<ScanInfo>> info = (*reader)->NextScan();
    if (!info.ok()) return info.status();
    if (!*info) return scans;
    scans.push_back({**info, {}});
    PointBlock block;
    while (true) {
      absl::StatusOr<size_t> n = (*reader)->Read(block_size, &block);
      if (!n.ok()) return n.status();
      if (*n == 0) break;
      EXPECT_EQ(block.fields, (*info)->fields);
      Append(block, &scans.back().points);
    }
  }
}

constexpr char kHeaderRotZ90[] =
    "10 20 1\n"
    "0 1 0\n"
    "-1 0 0\n"
    "0 0 1\n"
    "0 1 0 0\n"
    "-1 0 0 0\n"
    "0 0 1 0\n"
    "10 20 1 1\n";

// A 2-column, 3-row scan rotated 90 degrees about z and moved to (10, 20, 1), with two no-return
// cells. The expected world points follow from [x y z 1] * M by hand.
TEST(PtxReaderTest, KnownTransformGivesExpectedWorldPoints) {
  const std::string text = absl::StrCat("2\n3\n", kHeaderRotZ90,
                                        "1 0 0 0.5\n"   // column 0, row 0
                                        "0 0 0 0.5\n"   // no return
                                        "0 2 0 0.25\n"  // column 0, row 2
                                        "0 0 1 1\n"     // column 1, row 0
                                        "0 0 0\n"       // no return, written short
                                        "3 0 0 0\n");   // column 1, row 2
  absl::StatusOr<std::vector<Scan>> scans = ReadAll(text);
  ASSERT_TRUE(scans.ok()) << scans.status();
  ASSERT_EQ(scans->size(), 1u);
  const Scan& scan = (*scans)[0];
  EXPECT_EQ(scan.info.name, "scan 1");
  EXPECT_EQ(scan.info.columns, 2);
  EXPECT_EQ(scan.info.rows, 3);
  EXPECT_FALSE(scan.info.point_count.has_value());
  EXPECT_EQ(scan.info.fields, kFieldIntensity | kFieldRowColumn);
  ASSERT_TRUE(scan.info.origin.has_value());
  EXPECT_TRUE(scan.info.origin->isApprox(Eigen::Vector3d(10, 20, 1)));

  const std::vector<Eigen::Vector3d> world = {{10, 21, 1}, {8, 20, 1}, {10, 20, 2}, {10, 23, 1}};
  const std::vector<int32_t> rows = {0, 2, 0, 2};
  const std::vector<int32_t> columns = {0, 0, 1, 1};
  const std::vector<float> intensities = {0.5f, 0.25f, 1.0f, 0.0f};
  ASSERT_EQ(scan.points.size(), world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    const Eigen::Vector3d p =
        scan.info.pose.Apply({scan.points.x[i], scan.points.y[i], scan.points.z[i]});
    EXPECT_LT((p - world[i]).norm(), 1e-12) << i << ": " << p.transpose();
    EXPECT_EQ(scan.points.row[i], rows[i]) << i;
    EXPECT_EQ(scan.points.column[i], columns[i]) << i;
    EXPECT_EQ(scan.points.intensity[i], intensities[i]) << i;
  }
}

TEST(PtxReaderTest, ScansBlocksSkippingAndLineEndings) {
  const std::string scan1 =
      absl::StrCat("1\n3\n", kHeaderRotZ90, "1 1 1 0.1\n2 2 2 0.2\n3 3 3 0.3\n");
  const std::string scan2 = absl::StrCat("2\n1\n", kHeaderRotZ90, "4 4 4 0.4\n5 5 5 0.5\n");
  // CRLF, blank lines between scans and at the end, tabs and extra spaces between values.
  const std::string text = absl::StrReplaceAll(absl::StrCat(scan1, "\n  \n", scan2, "\n"),
                                               {{"\n", "\r\n"}, {"4 4 4", "4\t 4  4"}});
  for (size_t block_size : {1, 2, 1000}) {
    absl::StatusOr<std::vector<Scan>> scans = ReadAll(text, block_size);
    ASSERT_TRUE(scans.ok()) << scans.status();
    ASSERT_EQ(scans->size(), 2u);
    EXPECT_EQ((*scans)[0].points.size(), 3u);
    EXPECT_EQ((*scans)[1].info.name, "scan 2");
    EXPECT_EQ((*scans)[1].points.x, (std::vector<double>{4, 5}));
    EXPECT_EQ((*scans)[1].points.column, (std::vector<int32_t>{0, 1}));
  }

  // NextScan skips what was not read.
  absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenPtxReader(MemorySource(text));
  ASSERT_TRUE(reader.ok());
  ASSERT_TRUE((*reader)->NextScan().ok());
  PointBlock block;
  ASSERT_EQ(*(*reader)->Read(1, &block), 1u);
  absl::StatusOr<std::optional<ScanInfo>> second = (*reader)->NextScan();
  ASSERT_TRUE(second.ok() && second->has_value()) << second.status();
  ASSERT_EQ(*(*reader)->Read(10, &block), 2u);
  EXPECT_EQ(block.x[0], 4);
  EXPECT_FALSE(*(*reader)->NextScan());
}

TEST(PtxReaderTest, ColourDecidedByFirstRealPointAfterShortPlaceholders) {
  const std::string text = absl::StrCat("3\n1\n", kHeaderRotZ90,
                                        "0 0 0 0.5\n"
                                        "1 2 3 0.75 10 20 30\n"
                                        "0 0 0 0.5 0 0 0\n");
  absl::StatusOr<std::vector<Scan>> scans = ReadAll(text);
  ASSERT_TRUE(scans.ok()) << scans.status();
  const Scan& scan = (*scans)[0];
  EXPECT_EQ(scan.info.fields, kFieldIntensity | kFieldRowColumn | kFieldColor);
  ASSERT_EQ(scan.points.size(), 1u);
  EXPECT_EQ(scan.points.red[0], 10);
  EXPECT_EQ(scan.points.green[0], 20);
  EXPECT_EQ(scan.points.blue[0], 30);
  EXPECT_EQ(scan.points.column[0], 1);
}

TEST(PtxReaderTest, EmptyInputHasNoScans) {
  absl::StatusOr<std::vector<Scan>> scans = ReadAll("");
  ASSERT_TRUE(scans.ok());
  EXPECT_TRUE(scans->empty());
}

TEST(PtxReaderTest, LongSingleRowIsAccepted) {
  // Past kPtxMaxDimension columns is fine with 1 row (an unstructured list); here the file then
  // ends early, which is the error expected rather than one about the size.
  absl::StatusOr<std::vector<Scan>> scans =
      ReadAll(absl::StrCat("2000000\n1\n", kHeaderRotZ90, "1 1 1 0.5\n"));
  ASSERT_FALSE(scans.ok());
  EXPECT_THAT(scans.status().message(), HasSubstr("input ends after 1 of the 2000000"));
}

struct BadCase {
  const char* name;
  std::string text;
  int line;
  const char* message;
};

// Names the case in test listings rather than dumping its bytes.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class PtxBadInputTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(PtxBadInputTest, FailsNamingFileAndLine) {
  const BadCase& bad = GetParam();
  absl::StatusOr<std::vector<Scan>> scans = ReadAll(bad.text);
  ASSERT_FALSE(scans.ok()) << bad.name;
  EXPECT_THAT(scans.status().message(), HasSubstr(absl::StrCat("test.ptx: line ", bad.line, ": ")));
  EXPECT_THAT(scans.status().message(), HasSubstr(bad.message));
}

std::string Scan2x2(absl::string_view points) {
  return absl::StrCat("2\n2\n", kHeaderRotZ90, points);
}

constexpr char kGood4[] = "1 1 1 0.5\n";
// Header lines 1-10, so the points are on lines 11-14 (and a second scan starts on line 15).
INSTANTIATE_TEST_SUITE_P(
    Cases, PtxBadInputTest,
    ::testing::Values(
        BadCase{"negative columns", absl::StrCat("-2\n2\n", kHeaderRotZ90), 1, "whole number"},
        BadCase{"fractional rows", absl::StrCat("2\n2.5\n", kHeaderRotZ90), 2, "whole number"},
        BadCase{"text columns", "abc\n", 1, "whole number"},
        BadCase{"zero rows", absl::StrCat("2\n0\n", kHeaderRotZ90), 2, "whole number"},
        BadCase{"huge dimension", absl::StrCat("2000000\n2\n", kHeaderRotZ90), 1, "at most"},
        BadCase{"huge product", absl::StrCat("100000\n20000\n", kHeaderRotZ90), 1, "at most"},
        BadCase{"header ends", "2\n2\n1 2 3\n", 4, "input ends in the header"},
        BadCase{"short position", "2\n2\n1 2\n", 3, "scanner position: 2 values, expected 3"},
        BadCase{"short matrix row", absl::StrReplaceAll(Scan2x2(""), {{"0 0 1 0\n", "0 0 1\n"}}), 9,
                "row 3 of the 4x4 transform"},
        BadCase{"scaled matrix", absl::StrReplaceAll(Scan2x2(""), {{"0 1 0 0\n", "0 2 0 0\n"}}), 7,
                "not a rotation and translation"},
        BadCase{"reflection", absl::StrReplaceAll(Scan2x2(""), {{"0 0 1 0\n", "0 0 -1 0\n"}}), 7,
                "not a rotation and translation"},
        BadCase{"projective column",
                absl::StrReplaceAll(Scan2x2(""), {{"0 0 1 0\n", "0 0 1 0.1\n"}}), 7,
                "not a rotation and translation"},
        BadCase{"nan in header",
                absl::StrReplaceAll(Scan2x2(""), {{"10 20 1 1\n", "10 nan 1 1\n"}}), 10,
                "NaN or infinite"},
        BadCase{"truncated", Scan2x2(absl::StrCat(kGood4, kGood4, kGood4)), 14,
                "input ends after 3 of the 4 point lines of scan 1"},
        BadCase{
            "truncated second scan",
            absl::StrCat(Scan2x2(absl::StrCat(kGood4, kGood4, kGood4, kGood4)), Scan2x2(kGood4)),
            26, "input ends after 1 of the 4 point lines of scan 2"},
        BadCase{"too few values", Scan2x2(absl::StrCat(kGood4, "1 1 1\n", kGood4, kGood4)), 12,
                "3 values, but this scan's first point (line 11) has 4"},
        BadCase{"too many values", Scan2x2("1 1 1 0.5 1 1 1 1\n"), 11, "more than 7 values"},
        BadCase{"first point of 5", Scan2x2("1 1 1 0.5 1\n"), 11, "5 values"},
        BadCase{"mixed 4 then 7",
                Scan2x2(absl::StrCat(kGood4, kGood4, "1 1 1 0.5 9 9 9\n", kGood4)), 13,
                "7 values, but this scan's first point (line 11) has 4"},
        BadCase{"mixed 7 then 4",
                Scan2x2(absl::StrCat("1 1 1 0.5 9 9 9\n", kGood4, kGood4, kGood4)), 12,
                "4 values, but this scan's first point (line 11) has 7"},
        BadCase{"nan", Scan2x2(absl::StrCat(kGood4, "nan 1 1 0.5\n", kGood4, kGood4)), 12,
                "NaN or infinite"},
        BadCase{"inf", Scan2x2(absl::StrCat(kGood4, kGood4, "1 -inf 1 0.5\n", kGood4)), 13,
                "NaN or infinite"},
        BadCase{"overflow", Scan2x2(absl::StrCat(kGood4, "1 1e999 1 0.5\n", kGood4, kGood4)), 12,
                "'1e999' is not a number"},
        BadCase{"not a number", Scan2x2(absl::StrCat(kGood4, "1 1 1.5x 0.5\n", kGood4, kGood4)), 12,
                "'1.5x' is not a number"},
        BadCase{"intensity range", Scan2x2(absl::StrCat(kGood4, "1 1 1 7\n", kGood4, kGood4)), 12,
                "intensity 7 is outside [0, 1]"},
        BadCase{"colour range", Scan2x2("1 1 1 0.5 9 9 9\n1 1 1 0.5 9 256 9\n1 1 1 0.5 9 9 9\n"),
                12, "colour 256"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      return absl::StrReplaceAll(info.param.name, {{" ", "_"}});
    });

}  // namespace
}  // namespace scanforge
