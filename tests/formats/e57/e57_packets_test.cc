// Files built by hand the ways other writers may build them: streams cut into packets at uneven
// byte boundaries (values' bits continue in the next packet), empty and index packets among the
// data packets, fields narrower than a byte or of zero bits, an extension field, spherical
// coordinates, invalid states.

#include <gtest/gtest.h>

#include <cmath>

#include "absl/strings/str_replace.h"
#include "common/formats/e57/bitpack.h"
#include "common/formats/e57/e57_model.h"
#include "tests/formats/e57/e57_test_util.h"

namespace scanforge::e57_test {
namespace {

using e57::Encoding;
using e57::FieldCodec;

struct HandField {
  std::string name;
  FieldCodec codec;
  std::vector<double> values = {};  // stored integers for integer kinds
  bool extension = false;
};

void AppendPacket(std::string* logical, std::string packet) {
  packet.resize((packet.size() + 3) / 4 * 4, '\0');
  e57::StoreLittle<uint16_t>(packet.data() + 2, static_cast<uint16_t>(packet.size() - 1));
  logical->append(packet);
}

// One scan whose streams go into packets of a few dozen bytes each, cut without regard to
// values or words, with an empty packet first and an index packet among the data packets.
std::string BuildFile(const std::vector<HandField>& fields, const e57::E57Scan& metadata) {
  std::vector<std::string> streams;
  for (const HandField& field : fields) {
    e57::BitPacker packer(field.codec);
    for (double v : field.values) {
      if (field.codec.is_integer()) {
        packer.PutInteger(static_cast<int64_t>(v));
      } else {
        packer.PutFloat(v);
      }
    }
    packer.Finish();
    streams.emplace_back(packer.ready().begin(), packer.ready().end());
  }

  std::string logical(48, '\0');
  const uint64_t section = logical.size();
  logical.append(32, '\0');
  const uint64_t first_packet = logical.size();
  AppendPacket(&logical, std::string("\x02\0\0\0\0\0\0\0", 8));  // empty packet
  std::vector<size_t> taken(streams.size(), 0);
  for (int k = 0;; ++k) {
    std::string header(6 + 2 * streams.size(), '\0'), buffers;
    header[0] = 1;
    e57::StoreLittle<uint16_t>(header.data() + 4, static_cast<uint16_t>(streams.size()));
    bool left = false;
    for (size_t i = 0; i < streams.size(); ++i) {
      const size_t want = k % 4 == 3 ? 0 : (k * 7 + i * 13) % 37 + 1;
      const size_t n = std::min(want, streams[i].size() - taken[i]);
      e57::StoreLittle<uint16_t>(header.data() + 6 + 2 * i, static_cast<uint16_t>(n));
      buffers.append(streams[i], taken[i], n);
      taken[i] += n;
      left |= taken[i] < streams[i].size();
    }
    AppendPacket(&logical, header + buffers);
    if (k == 2) AppendPacket(&logical, std::string(16, '\0'));  // index packet, no entries
    if (!left && k % 4 != 3) break;
  }
  e57::StoreLittle<uint8_t>(logical.data() + section, 1);
  e57::StoreLittle<uint64_t>(logical.data() + section + 8, logical.size() - section);
  e57::StoreLittle<uint64_t>(logical.data() + section + 16, e57::LogicalToPhysical(first_packet));

  e57::E57Scan scan = metadata;
  scan.section_offset = e57::LogicalToPhysical(section);
  scan.record_count = fields[0].values.size();
  for (const HandField& field : fields) {
    scan.prototype.push_back(e57::PrototypeField{field.name, field.extension, field.codec, {}});
  }
  std::string xml = e57::RenderE57Xml({scan}, "{hand}", 0);
  // The renderer knows no extensions: give the extension field its namespace.
  xml = absl::StrReplaceAll(xml, {{"<extra ", "<demo:extra "},
                                  {"xmlns=\"", "xmlns:demo=\"http://example.com/demo\" xmlns=\""}});
  const uint64_t xml_offset = logical.size();
  logical += xml;
  const uint64_t pages = (logical.size() + e57::kPagePayload - 1) / e57::kPagePayload;
  std::memcpy(logical.data(), "ASTM-E57", 8);
  e57::StoreLittle<uint32_t>(logical.data() + 8, 1);
  e57::StoreLittle<uint64_t>(logical.data() + 16, pages * e57::kPageSize);
  e57::StoreLittle<uint64_t>(logical.data() + 24, e57::LogicalToPhysical(xml_offset));
  e57::StoreLittle<uint64_t>(logical.data() + 32, xml.size());
  e57::StoreLittle<uint64_t>(logical.data() + 40, e57::kPageSize);
  return Repage(std::move(logical));
}

FieldCodec Integer(int64_t minimum, int64_t maximum) {
  return FieldCodec{Encoding::kInteger, minimum, maximum};
}

TEST(E57Packets, UnevenPacketsNarrowAndEmptyFields) {
  constexpr size_t kRecords = 1001;
  const FieldCodec coordinate{Encoding::kScaledInteger, -262144, 262143, 0.001, 0.5};  // 19 bits
  std::vector<HandField> fields = {
      {"cartesianX", coordinate},
      {"cartesianY", coordinate},
      {"cartesianZ", coordinate},
      {"cartesianInvalidState", Integer(0, 2)},
      {"intensity", Integer(0, 4095)},
      {"colorRed", Integer(7, 7)},  // zero bits
      {"colorGreen", Integer(0, 1)},
      {"colorBlue", Integer(0, 255)},
      {"rowIndex", Integer(0, 5)},
      {"columnIndex", Integer(0, 1000)},
      {"extra", FieldCodec{Encoding::kDouble}, {}, true},
  };
  for (size_t r = 0; r < kRecords; ++r) {
    const double v[] = {static_cast<double>(r * 523 % 524288) - 262144,
                        static_cast<double>(262143 - r * 7),
                        -static_cast<double>(r),
                        r == 10   ? 2.0
                        : r == 11 ? 1.0
                                  : 0.0,
                        static_cast<double>(r * 4 % 4096),
                        7,
                        static_cast<double>(r % 2),
                        static_cast<double>(r % 256),
                        static_cast<double>(r % 6),
                        static_cast<double>(r % 1001),
                        r * 0.25};
    for (size_t f = 0; f < fields.size(); ++f) fields[f].values.push_back(v[f]);
  }
  e57::E57Scan metadata;
  metadata.name = "hand";
  metadata.row_maximum = 5;
  metadata.column_maximum = 1000;
  metadata.intensity_limits = e57::Range{0, 4095};
  absl::StatusOr<std::vector<ScanData>> scans =
      ReadAll(MemorySource(BuildFile(fields, metadata)), 100);
  ASSERT_TRUE(scans.ok()) << scans.status();
  ASSERT_EQ(scans->size(), 1u);
  const ScanData& scan = (*scans)[0];
  EXPECT_EQ(scan.info.point_count, kRecords);
  EXPECT_EQ(scan.info.fields, kFieldIntensity | kFieldColor | kFieldRowColumn);
  EXPECT_EQ(scan.info.rows, 6);
  EXPECT_EQ(scan.info.columns, 1001);
  ASSERT_EQ(scan.points.size(), kRecords - 2);  // records 10 and 11 are not points
  size_t i = 0;
  for (size_t r = 0; r < kRecords; ++r, ++i) {
    if (r == 10 || r == 11) {
      --i;
      continue;
    }
    ASSERT_DOUBLE_EQ(scan.points.x[i], fields[0].values[r] * 0.001 + 0.5) << r;
    ASSERT_DOUBLE_EQ(scan.points.y[i], fields[1].values[r] * 0.001 + 0.5) << r;
    ASSERT_DOUBLE_EQ(scan.points.z[i], fields[2].values[r] * 0.001 + 0.5) << r;
    ASSERT_FLOAT_EQ(scan.points.intensity[i], static_cast<float>(fields[4].values[r] / 4095)) << r;
    ASSERT_EQ(scan.points.red[i], 0) << r;  // limits 7..7 leave no range to place it in
    ASSERT_EQ(scan.points.green[i], r % 2 == 1 ? 255 : 0) << r;
    ASSERT_EQ(scan.points.blue[i], r % 256) << r;
    ASSERT_EQ(scan.points.row[i], static_cast<int32_t>(r % 6)) << r;
    ASSERT_EQ(scan.points.column[i], static_cast<int32_t>(r % 1001)) << r;
  }
}

TEST(E57Packets, SphericalCoordinatesBecomeCartesian) {
  const FieldCodec real{Encoding::kDouble};
  const std::vector<double> range = {1, 2, 3, 4, 5};
  const std::vector<double> azimuth = {0, M_PI / 2, M_PI, 0.3, -1};
  const std::vector<double> elevation = {0, 0, M_PI / 4, -0.2, 1.2};
  const std::vector<HandField> fields = {
      {"sphericalRange", real, range},
      {"sphericalAzimuth", real, azimuth},
      {"sphericalElevation", real, elevation},
      {"sphericalInvalidState", Integer(0, 2), {0, 0, 0, 1, 0}},  // 1: a direction only
  };
  absl::StatusOr<std::vector<ScanData>> scans = ReadAll(MemorySource(BuildFile(fields, {})));
  ASSERT_TRUE(scans.ok()) << scans.status();
  const PointBlock& p = (*scans)[0].points;
  ASSERT_EQ(p.size(), 4u);
  size_t i = 0;
  for (size_t r = 0; r < range.size(); ++r) {
    if (r == 3) continue;
    EXPECT_NEAR(p.x[i], range[r] * std::cos(elevation[r]) * std::cos(azimuth[r]), 1e-12) << r;
    EXPECT_NEAR(p.y[i], range[r] * std::cos(elevation[r]) * std::sin(azimuth[r]), 1e-12) << r;
    EXPECT_NEAR(p.z[i], range[r] * std::sin(elevation[r]), 1e-12) << r;
    ++i;
  }
}

TEST(E57Packets, InfiniteCoordinateNamesItsRecord) {
  const FieldCodec real{Encoding::kFloat};
  const std::vector<HandField> fields = {
      {"cartesianX", real, {1, 2, 3}},
      {"cartesianY", real, {1, INFINITY, 3}},
      {"cartesianZ", real, {1, 2, 3}},
  };
  const absl::Status s = ReadAll(MemorySource(BuildFile(fields, {}), "inf.e57")).status();
  EXPECT_NE(s.message().find("inf.e57: data3D[0] \"scan 0\": record 1: coordinates (2, inf, 2)"),
            std::string::npos)
      << s;
}

}  // namespace
}  // namespace scanforge::e57_test
