// What the writer puts in a file, byte by byte: what other readers rely on beyond what our own
// reader checks (packet sizes and alignment, the index packet, the XML elements they require).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/formats/e57/e57_model.h"
#include "common/formats/e57/e57_writer.h"
#include "common/formats/e57/xml_tree.h"
#include "tests/formats/e57/e57_test_util.h"

namespace scanforge::e57_test {
namespace {

using ::testing::HasSubstr;

class StructureTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const TempFile temp("structure.e57");
    const std::string& path = temp.path();
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenE57Writer(path);
    ASSERT_TRUE(writer.ok());
    ScanInfo big;
    big.name = "big";
    big.fields = kFieldIntensity | kFieldColor;
    ASSERT_TRUE((*writer)->BeginScan(big).ok());
    // About 300 packets.
    for (int i = 0; i < 40; ++i) {
      ASSERT_TRUE((*writer)->Write(SyntheticPoints(25'000, big.fields, 1, i)).ok());
    }
    ASSERT_TRUE((*writer)->BeginScan(ScanInfo{}).ok());
    ASSERT_TRUE((*writer)->Finish().ok());
    file_ = new std::string(FileBytes(path));
  }
  static void TearDownTestSuite() { delete file_; }

  static std::string* file_;
};
std::string* StructureTest::file_ = nullptr;

TEST_F(StructureTest, HeaderAndPages) {
  const std::string& file = *file_;
  ASSERT_EQ(file.size() % 1024, 0u);
  EXPECT_EQ(file.substr(0, 8), "ASTM-E57");
  EXPECT_EQ(e57::LoadLittle<uint32_t>(file.data() + 8), 1u);
  EXPECT_EQ(e57::LoadLittle<uint32_t>(file.data() + 12), 0u);
  const E57Header h = HeaderOf(Unpage(file));
  EXPECT_EQ(h.physical_length, file.size());
  EXPECT_EQ(h.page_size, 1024u);
  for (size_t page = 0; page < file.size() / 1024; ++page) {
    const char* p = file.data() + page * 1024;
    ASSERT_EQ(e57::LoadBig32(p + 1020), e57::Crc32c(absl::MakeConstSpan(p, 1020))) << page;
  }
}

TEST_F(StructureTest, XmlHasWhatOtherReadersRequire) {
  const std::string xml = XmlOf(*file_);
  EXPECT_THAT(xml, HasSubstr("<e57Root type=\"Structure\" "
                             "xmlns=\"http://www.astm.org/COMMIT/E57/2010-e57-v1.0\">"));
  EXPECT_THAT(xml, HasSubstr("<images2D type=\"Vector\" allowHeterogeneousChildren=\"1\">"));
  EXPECT_THAT(xml, HasSubstr("<cartesianInvalidState type=\"Integer\" minimum=\"0\" "
                             "maximum=\"2\"/>"));
  EXPECT_THAT(xml, HasSubstr("<cartesianX type=\"ScaledInteger\" minimum=\"-2147483648\" "
                             "maximum=\"2147483647\" scale=\"0.0001\" offset=\"0\"/>"));
  EXPECT_THAT(xml, HasSubstr("<intensity type=\"Float\" precision=\"single\" minimum=\"0\" "
                             "maximum=\"1\"/>"));
  EXPECT_THAT(xml, HasSubstr("<colorRed type=\"Integer\" minimum=\"0\" maximum=\"255\"/>"));
  EXPECT_THAT(xml, HasSubstr("recordCount=\"1000000\""));
  EXPECT_THAT(xml, HasSubstr("recordCount=\"0\""));
}

// Walks every compressed vector's section packet by packet.
TEST_F(StructureTest, SectionsHoldAlignedPacketsAndAnIndex) {
  const std::string logical = Unpage(*file_);
  e57::XmlTreeParser parser({"data3D"});
  ASSERT_TRUE(parser.Feed(XmlOf(*file_), true).ok());
  absl::StatusOr<e57::XmlElement> root = parser.TakeRoot();
  ASSERT_TRUE(root.ok());
  absl::StatusOr<std::vector<e57::E57Scan>> scans = e57::ParseE57Scans(*root);
  ASSERT_TRUE(scans.ok()) << scans.status();
  ASSERT_EQ(scans->size(), 2u);
  for (const e57::E57Scan& scan : *scans) {
    SCOPED_TRACE(scan.name);
    const uint64_t start = *e57::PhysicalToLogical(scan.section_offset);
    EXPECT_EQ(start % 4, 0u);
    const char* h = logical.data() + start;
    ASSERT_EQ(h[0], 1);
    const uint64_t end = start + e57::LoadLittle<uint64_t>(h + 8);
    const uint64_t data = *e57::PhysicalToLogical(e57::LoadLittle<uint64_t>(h + 16));
    const uint64_t index = *e57::PhysicalToLogical(e57::LoadLittle<uint64_t>(h + 24));
    EXPECT_EQ(data, start + 32);
    size_t data_packets = 0, index_packets = 0;
    std::vector<uint64_t> data_offsets;
    for (uint64_t at = data; at < end;) {
      ASSERT_EQ(at % 4, 0u);
      const char* p = logical.data() + at;
      const uint64_t length = e57::LoadLittle<uint16_t>(p + 2) + 1ull;
      ASSERT_EQ(length % 4, 0u);
      ASSERT_LE(at + length, end);
      if (p[0] == 1) {
        ASSERT_EQ(index_packets, 0u) << "data packets come before the index";
        ASSERT_EQ(e57::LoadLittle<uint16_t>(p + 4), scan.prototype.size());
        uint64_t bytes = 6 + 2 * scan.prototype.size();
        for (size_t i = 0; i < scan.prototype.size(); ++i) {
          bytes += e57::LoadLittle<uint16_t>(p + 6 + 2 * i);
        }
        ASSERT_LE(bytes, length);
        ASSERT_GT(bytes + 4, length) << "padding is at most 3 bytes";
        // Packets leave the writer close to full, except the last.
        if (at + length < index) {
          EXPECT_GT(length, 65536u * 7 / 8);
        }
        data_offsets.push_back(e57::LogicalToPhysical(at));
        ++data_packets;
      } else {
        ASSERT_EQ(p[0], 0);
        ASSERT_EQ(at, index);
        const size_t entries = e57::LoadLittle<uint16_t>(p + 4);
        ASSERT_EQ(length, 16 + 16 * entries);
        // One entry per data packet, as long as they fit one index packet.
        ASSERT_EQ(entries, data_packets);
        uint64_t previous_record = 0;
        for (size_t i = 0; i < entries; ++i) {
          const uint64_t record = e57::LoadLittle<uint64_t>(p + 16 + 16 * i);
          const uint64_t offset = e57::LoadLittle<uint64_t>(p + 24 + 16 * i);
          EXPECT_TRUE(std::find(data_offsets.begin(), data_offsets.end(), offset) !=
                      data_offsets.end());
          EXPECT_GE(record, previous_record);
          EXPECT_LT(record, std::max<uint64_t>(scan.record_count, 1));
          previous_record = record;
        }
        ++index_packets;
      }
      at += length;
    }
    EXPECT_GE(data_packets, 1u);
    EXPECT_EQ(index_packets, 1u);
    if (scan.record_count > 0) {
      EXPECT_GT(data_packets, 250u);
    }
  }
}

}  // namespace
}  // namespace scanforge::e57_test
