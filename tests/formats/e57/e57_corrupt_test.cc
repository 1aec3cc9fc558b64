// Damaged and lying inputs: each must give an error that says what and where, never a crash,
// a hang or points that are not in the file.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "common/formats/e57/e57_writer.h"
#include "tests/formats/e57/e57_test_util.h"

namespace scanforge::e57_test {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;

absl::Status ReadBytes(std::string bytes) {
  return ReadAll(MemorySource(std::move(bytes), "damaged.e57")).status();
}

// A small file of our own: three scans, about 12 pages, float coordinates (exact bytes).
const std::string& SmallFile() {
  static const std::string* file = [] {
    const TempFile temp("small.e57");
    const std::string& path = temp.path();
    E57WriterOptions options;
    options.coordinates = E57WriterOptions::Coordinates::kFloat;
    auto writer = OpenE57Writer(path, options);
    ScanInfo info;
    info.fields = kFieldIntensity;
    for (int s = 0; s < 3; ++s) {
      if (!(*writer)->BeginScan(info).ok() ||
          !(*writer)->Write(SyntheticPoints(300 * s + 1, kFieldIntensity, 1, s)).ok()) {
        std::abort();
      }
    }
    if (!(*writer)->Finish().ok()) std::abort();
    return new std::string(FileBytes(path));
  }();
  return *file;
}

TEST(E57Corrupt, OurFileIsSound) { EXPECT_TRUE(ReadBytes(SmallFile()).ok()); }

TEST(E57Corrupt, TruncatedAnywhere) {
  const std::string& file = SmallFile();
  for (size_t size = 0; size < file.size(); size += (size % 1024 == 0 ? 1 : 37)) {
    const absl::Status s = ReadBytes(file.substr(0, size));
    ASSERT_FALSE(s.ok()) << size;
    EXPECT_THAT(s.message(), HasSubstr("damaged.e57")) << size;
    EXPECT_THAT(s.message(), AnyOf(HasSubstr("truncated"), HasSubstr("whole number"))) << s;
  }
  for (const char* name : {"bunnyInt19.e57", "tinyCartesianFloatRgb.e57"}) {
    const std::string real = FileBytes(SharedE57(name));
    for (size_t size : {real.size() - 1024, real.size() - 1, size_t{1024}, size_t{4096}}) {
      EXPECT_FALSE(ReadBytes(real.substr(0, size)).ok()) << name << " " << size;
    }
  }
}

TEST(E57Corrupt, FlippedBitNamesItsPage) {
  const std::string& file = SmallFile();
  const size_t pages = file.size() / 1024;
  size_t caught = 0;
  for (size_t page = 0; page < pages; ++page) {
    for (size_t at : {size_t{17}, size_t{1022}}) {  // payload, then the checksum itself
      std::string bad = file;
      bad[page * 1024 + at] ^= 0x10;
      const absl::Status s = ReadBytes(bad);
      // Pages that hold only an index packet are never read: the reader has no use for them.
      if (s.ok()) continue;
      ++caught;
      EXPECT_EQ(s.code(), absl::StatusCode::kDataLoss) << s;
      EXPECT_THAT(s.message(), HasSubstr(absl::StrCat("damaged.e57: page ", page, " (byte offset ",
                                                      page * 1024, ")")));
    }
  }
  EXPECT_GE(caught, 2 * (pages - 1));
}

TEST(E57Corrupt, BadHeader) {
  std::string bad = Unpage(SmallFile());
  bad[3] = 'X';
  EXPECT_THAT(ReadBytes(Repage(bad)).message(), HasSubstr("not an E57 file"));

  bad = Unpage(SmallFile());
  e57::StoreLittle<uint32_t>(bad.data() + 8, 2);
  EXPECT_EQ(ReadBytes(Repage(bad)).code(), absl::StatusCode::kUnimplemented);

  bad = Unpage(SmallFile());
  e57::StoreLittle<uint64_t>(bad.data() + 40, 4096);
  EXPECT_THAT(ReadBytes(Repage(bad)).message(), HasSubstr("page size 4096"));

  bad = Unpage(SmallFile());
  e57::StoreLittle<uint64_t>(bad.data() + 16, SmallFile().size() + 1024);
  EXPECT_THAT(ReadBytes(Repage(bad)).message(), HasSubstr("truncated"));

  for (const auto& [offset, length] : {std::pair<uint64_t, uint64_t>{SmallFile().size(), 10},
                                       {1021, 10},
                                       {48, 1u << 30},
                                       {48, 0}}) {
    bad = Unpage(SmallFile());
    e57::StoreLittle<uint64_t>(bad.data() + 24, offset);
    e57::StoreLittle<uint64_t>(bad.data() + 32, length);
    EXPECT_THAT(ReadBytes(Repage(bad)).message(), HasSubstr("XML section")) << offset;
  }
}

TEST(E57Corrupt, XmlThatLiesAboutCounts) {
  const std::string file = FileBytes(SharedE57("tinyCartesianFloatRgb.e57"));
  // One record more than the packets hold.
  absl::Status s = ReadBytes(WithXml(file, [](std::string xml) {
    return absl::StrReplaceAll(xml, {{"recordCount=\"2090\"", "recordCount=\"2091\""}});
  }));
  EXPECT_THAT(s.message(), HasSubstr("data3D[0] \"exp2.fls.subsampled\""));
  EXPECT_THAT(s.message(), HasSubstr("the section ends after 2090 of 2091 records"));
  // Far more than the section could hold.
  s = ReadBytes(WithXml(file, [](std::string xml) {
    return absl::StrReplaceAll(xml,
                               {{"recordCount=\"2090\"", "recordCount=\"18446744073709551615\""}});
  }));
  EXPECT_THAT(s.message(), HasSubstr("recordCount 18446744073709551615 is more than"));
  s = ReadBytes(WithXml(file, [](std::string xml) {
    return absl::StrReplaceAll(xml, {{"recordCount=\"2090\"", "recordCount=\"-5\""}});
  }));
  EXPECT_THAT(s.message(), HasSubstr("recordCount"));
}

TEST(E57Corrupt, XmlThatLiesAboutOffsets) {
  const std::string file = FileBytes(SharedE57("tinyCartesianFloatRgb.e57"));
  for (const char* offset : {"999999999", "1021", "31568"}) {  // past the end, a CRC, the XML
    const absl::Status s = ReadBytes(WithXml(file, [&](std::string xml) {
      return absl::StrReplaceAll(
          xml, {{"fileOffset=\"48\"", absl::StrCat("fileOffset=\"", offset, "\"")}});
    }));
    ASSERT_FALSE(s.ok()) << offset;
    EXPECT_THAT(s.message(), HasSubstr("data3D[0]")) << s;
  }
}

TEST(E57Corrupt, BadXml) {
  const std::string file = SmallFile();
  const std::pair<const char*, const char*> cases[] = {
      {"</e57Root>", ""},       // unclosed
      {"<data3D", "<<data3D"},  // not well-formed
      {"<?xml version=\"1.0\" encoding=\"UTF-8\"?>",
       "<?xml version=\"1.0\"?><!DOCTYPE e57Root [<!ENTITY a \"aaaa\">]>"},  // entity bombs
      {"e57Root type", "e57Rooty type"},                                     // wrong root
      {"<cartesianY type=\"Float\" precision=\"single\"",
       "<cartesianY type=\"Float\" precision=\"double\""},  // mixed encodings
      {"<cartesianZ type", "<cartesianW type"},             // incomplete coordinates
      {"precision=\"single\"", "precision=\"half\""},
      {"<codecs type=\"Vector\" allowHeterogeneousChildren=\"1\">",
       "<codecs type=\"Vector\" allowHeterogeneousChildren=\"1\"><vectorChild "
       "type=\"Structure\"/>"},
      {"minimum=\"0\" maximum=\"2\"", "minimum=\"3\" maximum=\"2\""},
      {"<translation type=\"Structure\">",
       "<translation type=\"Structure\"><x type=\"Float\">nan</x>"},
  };
  for (const auto& edit : cases) {
    const absl::Status s = ReadBytes(WithXml(file, [&](std::string xml) {
      return absl::StrReplaceAll(xml, {{edit.first, edit.second}});
    }));
    EXPECT_FALSE(s.ok()) << edit.second;
    EXPECT_THAT(s.message(), HasSubstr("damaged.e57: ")) << s;
  }
  // A field type compressed vectors cannot hold, in a file of the default (scaled) encoding.
  const std::string scaled = [] {
    const TempFile temp("scaled.e57");
    const std::string& path = temp.path();
    auto writer = OpenE57Writer(path);
    if (!(*writer)->BeginScan({}).ok() || !(*writer)->Write(SyntheticPoints(3, 0, 1, 0)).ok() ||
        !(*writer)->Finish().ok()) {
      std::abort();
    }
    return FileBytes(path);
  }();
  const absl::Status s = ReadBytes(WithXml(scaled, [](std::string xml) {
    return absl::StrReplaceAll(
        xml, {{"cartesianX type=\"ScaledInteger\"", "cartesianX type=\"String\""}});
  }));
  EXPECT_THAT(s.message(), HasSubstr("not supported"));
}

// The first data packet of the first scan of SmallFile(): section at logical 48, its header,
// then x, y, z, state and intensity bytestreams.
constexpr uint64_t kFirstPacket = 48 + 32;

TEST(E57Corrupt, NonFiniteCoordinateNamesTheRecord) {
  // Scan 0 has one point; its x is the first 4 bytes after the packet header.
  std::string nan(4, '\0');
  e57::StoreLittle<float>(nan.data(), NAN);
  const absl::Status s = ReadBytes(WithBytes(SmallFile(), kFirstPacket + 6 + 2 * 5, nan));
  EXPECT_THAT(s.message(), HasSubstr("data3D[0] \"scan 0\": record 0: coordinates (nan"));
}

TEST(E57Corrupt, StoredIntegerAboveItsMaximum) {
  // The state stream (2 bits, maximum 2) follows x, y and z of the single point.
  const absl::Status s = ReadBytes(WithBytes(SmallFile(), kFirstPacket + 6 + 2 * 5 + 12, "\x03"));
  EXPECT_THAT(s.message(), HasSubstr("field cartesianInvalidState: record 0: stored value 3 is "
                                     "above the declared maximum 2"));
}

TEST(E57Corrupt, BadPackets) {
  std::string bytestreams(2, '\0');
  e57::StoreLittle<uint16_t>(bytestreams.data(), 4);
  EXPECT_THAT(ReadBytes(WithBytes(SmallFile(), kFirstPacket + 4, bytestreams)).message(),
              HasSubstr("bytestreams"));
  EXPECT_THAT(ReadBytes(WithBytes(SmallFile(), kFirstPacket, "\x07")).message(),
              HasSubstr("unknown packet type 7"));
  EXPECT_THAT(ReadBytes(WithBytes(SmallFile(), kFirstPacket + 2, "\xff\xff")).message(),
              HasSubstr("runs past the end of the section"));
  EXPECT_THAT(ReadBytes(WithBytes(SmallFile(), 48, "\x02")).message(),
              HasSubstr("not 1 (compressed vector)"));
  std::string huge_length(8, '\0');
  e57::StoreLittle<uint64_t>(huge_length.data(), uint64_t{1} << 62);
  EXPECT_THAT(ReadBytes(WithBytes(SmallFile(), 48 + 8, huge_length)).message(),
              HasSubstr("does not fit in the file"));
}

}  // namespace
}  // namespace scanforge::e57_test
