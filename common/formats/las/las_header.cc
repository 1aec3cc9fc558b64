#include "common/formats/las/las_header.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"

namespace scanforge::las {
namespace {

static_assert(std::endian::native == std::endian::little,
              "LAS is little-endian; records are decoded with memcpy");

// Byte offsets of the header fields (LAS 1.4 R15, table 3).
constexpr int kSignatureAt = 0;
constexpr int kGlobalEncodingAt = 6;
constexpr int kVersionAt = 24;
constexpr int kSystemIdAt = 26;
constexpr int kSoftwareAt = 58;
constexpr int kCreationDayAt = 90;
constexpr int kCreationYearAt = 92;
constexpr int kHeaderSizeAt = 94;
constexpr int kPointOffsetAt = 96;
constexpr int kPointFormatAt = 104;
constexpr int kRecordLengthAt = 105;
constexpr int kLegacyCountAt = 107;
constexpr int kLegacyByReturnAt = 111;
constexpr int kScaleAt = 131;
constexpr int kOffsetAt = 155;
constexpr int kBoundsAt = 179;  // max x, min x, max y, min y, max z, min z
constexpr int kCountAt = 247;   // 1.4 only, as is what follows
constexpr int kByReturnAt = 255;

constexpr char kAxis[] = {'x', 'y', 'z'};

template <typename T>
T Load(const char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

template <typename T>
void Store(char* p, T value) {
  std::memcpy(p, &value, sizeof(T));
}

absl::Status HeaderError(const ByteSource& source, int offset, absl::string_view field,
                         absl::string_view message) {
  return absl::InvalidArgumentError(
      absl::StrCat(source.name(), ": offset ", offset, " (", field, "): ", message));
}

}  // namespace

std::optional<PointLayout> LayoutOfFormat(int format) {
  switch (format) {
    case 0:
      return PointLayout{20, false, -1};
    case 1:
      return PointLayout{28, false, -1};
    case 2:
      return PointLayout{26, false, 20};
    case 3:
      return PointLayout{34, false, 28};
    case 4:
      return PointLayout{57, false, -1};
    case 5:
      return PointLayout{63, false, 28};
    case 6:
      return PointLayout{30, true, -1};
    case 7:
      return PointLayout{36, true, 30};
    case 8:
      return PointLayout{38, true, 30};
    case 9:
      return PointLayout{59, true, -1};
    case 10:
      return PointLayout{67, true, 30};
    default:
      return std::nullopt;
  }
}

int HeaderSizeForMinor(int minor) { return minor >= 4 ? 375 : minor == 3 ? 235 : 227; }

absl::StatusOr<Header> ReadHeader(ByteSource& source) {
  const uint64_t file_size = source.size();
  char raw[375] = {};
  const size_t have = static_cast<size_t>(std::min<uint64_t>(file_size, sizeof(raw)));
  if (absl::Status s = source.ReadAt(0, absl::MakeSpan(raw, have)); !s.ok()) return s;

  if (have < 4 || std::memcmp(raw, "LASF", 4) != 0) {
    return HeaderError(
        source, kSignatureAt, "file signature",
        absl::StrCat("expected \"LASF\", found \"",
                     absl::CHexEscape(absl::string_view(raw, std::min<size_t>(have, 4))), "\""));
  }
  if (have < 227) {
    return absl::DataLossError(absl::StrCat(source.name(), ": offset ", have,
                                            ": the file ends inside the 227-byte LAS header"));
  }
  Header header;
  const int major = static_cast<uint8_t>(raw[kVersionAt]);
  header.version_minor = static_cast<uint8_t>(raw[kVersionAt + 1]);
  if (major != 1 || header.version_minor > 4) {
    return HeaderError(source, kVersionAt, "version",
                       absl::StrCat("LAS ", major, ".", header.version_minor,
                                    " is not supported (1.0 to 1.4 are)"));
  }
  header.header_size = Load<uint16_t>(raw + kHeaderSizeAt);
  const int needed = HeaderSizeForMinor(header.version_minor);
  if (header.header_size < needed) {
    return HeaderError(source, kHeaderSizeAt, "header size",
                       absl::StrCat(header.header_size, " is smaller than the ", needed,
                                    " bytes of a LAS 1.", header.version_minor, " header"));
  }
  if (header.header_size > file_size) {
    return absl::DataLossError(absl::StrCat(source.name(), ": offset ", kHeaderSizeAt,
                                            " (header size): ", header.header_size,
                                            " bytes, but the file has ", file_size));
  }
  header.point_offset = Load<uint32_t>(raw + kPointOffsetAt);
  if (header.point_offset < header.header_size || header.point_offset > file_size) {
    return HeaderError(source, kPointOffsetAt, "offset to point data",
                       absl::StrCat(header.point_offset, " is outside the file's ", file_size,
                                    " bytes after the ", header.header_size, "-byte header"));
  }

  const int format_id = static_cast<uint8_t>(raw[kPointFormatAt]);
  // LAZ marks compressed records by setting bit 7 (and 6) of the format id.
  if ((format_id & 0xc0) != 0) {
    return HeaderError(source, kPointFormatAt, "point data format",
                       absl::StrCat(format_id,
                                    " marks LAZ-compressed points, which are not supported; "
                                    "decompress the file to LAS first"));
  }
  const std::optional<PointLayout> layout = LayoutOfFormat(format_id);
  if (!layout.has_value()) {
    return HeaderError(source, kPointFormatAt, "point data format",
                       absl::StrCat("unknown format ", format_id, " (0 to 10 exist)"));
  }
  header.point_format = format_id;
  header.record_length = Load<uint16_t>(raw + kRecordLengthAt);
  if (header.record_length < layout->base_size) {
    return HeaderError(source, kRecordLengthAt, "point data record length",
                       absl::StrCat(header.record_length, " bytes is shorter than the ",
                                    layout->base_size, " bytes of point format ", format_id));
  }

  const uint32_t legacy_count = Load<uint32_t>(raw + kLegacyCountAt);
  int count_at = kLegacyCountAt;
  header.point_count = legacy_count;
  if (header.version_minor >= 4) {
    // Writers of formats 0-5 may leave the 64-bit count 0 and fill only the legacy one.
    const uint64_t count = Load<uint64_t>(raw + kCountAt);
    if (count != 0 || legacy_count == 0) {
      count_at = kCountAt;
      header.point_count = count;
    }
  }
  const uint64_t data_bytes = file_size - header.point_offset;
  if (header.point_count > data_bytes / header.record_length) {
    return absl::DataLossError(absl::StrCat(
        source.name(), ": offset ", count_at, " (number of point records): ", header.point_count,
        " records of ", header.record_length, " bytes from offset ", header.point_offset,
        " do not fit in the file's ", file_size, " bytes"));
  }

  for (int a = 0; a < 3; ++a) {
    header.scale[a] = Load<double>(raw + kScaleAt + 8 * a);
    header.offset[a] = Load<double>(raw + kOffsetAt + 8 * a);
    const std::string scale_field = absl::StrCat(std::string(1, kAxis[a]), " scale factor");
    if (!std::isfinite(header.scale[a]) || header.scale[a] == 0) {
      return HeaderError(source, kScaleAt + 8 * a, scale_field,
                         absl::StrCat(header.scale[a], " is not a usable scale"));
    }
    if (!std::isfinite(header.offset[a])) {
      return HeaderError(source, kOffsetAt + 8 * a,
                         absl::StrCat(std::string(1, kAxis[a]), " offset"),
                         absl::StrCat(header.offset[a], " is not finite"));
    }
    // Checking the extreme records once keeps every scaled coordinate finite.
    const double low = std::numeric_limits<int32_t>::min() * header.scale[a] + header.offset[a];
    const double high = std::numeric_limits<int32_t>::max() * header.scale[a] + header.offset[a];
    if (!std::isfinite(low) || !std::isfinite(high)) {
      return HeaderError(source, kScaleAt + 8 * a, scale_field,
                         absl::StrCat(header.scale[a], " with offset ", header.offset[a],
                                      " scales records to non-finite coordinates"));
    }
  }
  return header;
}

std::string EncodeHeader(const Header& header) {
  std::string bytes(HeaderSizeForMinor(header.version_minor), '\0');
  char* raw = bytes.data();
  std::memcpy(raw + kSignatureAt, "LASF", 4);
  Store<uint16_t>(raw + kGlobalEncodingAt, header.global_encoding);
  raw[kVersionAt] = 1;
  raw[kVersionAt + 1] = static_cast<char>(header.version_minor);
  constexpr char kName[] = "scanforge";
  std::memcpy(raw + kSystemIdAt, kName, sizeof(kName) - 1);
  std::memcpy(raw + kSoftwareAt, kName, sizeof(kName) - 1);
  Store<uint16_t>(raw + kCreationDayAt, header.creation_day);
  Store<uint16_t>(raw + kCreationYearAt, header.creation_year);
  Store<uint16_t>(raw + kHeaderSizeAt, static_cast<uint16_t>(bytes.size()));
  Store<uint32_t>(raw + kPointOffsetAt, header.point_offset);
  raw[kPointFormatAt] = static_cast<char>(header.point_format);
  Store<uint16_t>(raw + kRecordLengthAt, header.record_length);
  // 1.4 keeps the legacy counts for formats 0-5 when they fit and zeroes them otherwise, so
  // that older readers see either the truth or nothing.
  const bool legacy_fits =
      header.point_format < 6 && header.point_count <= std::numeric_limits<uint32_t>::max();
  Store<uint32_t>(raw + kLegacyCountAt,
                  legacy_fits ? static_cast<uint32_t>(header.point_count) : 0);
  for (int r = 0; r < 5; ++r) {
    Store<uint32_t>(raw + kLegacyByReturnAt + 4 * r,
                    legacy_fits ? static_cast<uint32_t>(header.points_by_return[r]) : 0);
  }
  for (int a = 0; a < 3; ++a) {
    Store<double>(raw + kScaleAt + 8 * a, header.scale[a]);
    Store<double>(raw + kOffsetAt + 8 * a, header.offset[a]);
    Store<double>(raw + kBoundsAt + 16 * a, header.max[a]);
    Store<double>(raw + kBoundsAt + 16 * a + 8, header.min[a]);
  }
  if (header.version_minor >= 4) {
    Store<uint64_t>(raw + kCountAt, header.point_count);
    for (int r = 0; r < 15; ++r) {
      Store<uint64_t>(raw + kByReturnAt + 8 * r, header.points_by_return[r]);
    }
  }
  return bytes;
}

}  // namespace scanforge::las
