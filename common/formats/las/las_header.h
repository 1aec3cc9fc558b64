#ifndef SCANFORGE_COMMON_FORMATS_LAS_LAS_HEADER_H_
#define SCANFORGE_COMMON_FORMATS_LAS_LAS_HEADER_H_

// The LAS public header block and point record layouts (ASPRS LAS 1.4 R15), shared by the LAS
// reader and writer.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"

namespace scanforge::las {

// Where the attributes the reader uses lie in one point data record format.
struct PointLayout {
  int base_size = 0;      // bytes a record of the format needs
  bool extended = false;  // formats 6-10: full-byte classification at byte 16
  int rgb_offset = -1;    // -1 when the format has no colour
};

// Formats 0-10. 4, 5, 9 and 10 are 1, 3, 6 and 8 with a waveform packet appended, which the
// reader skips like any extra bytes; the writer offers only those without waveforms.
std::optional<PointLayout> LayoutOfFormat(int format);

// The public header block size of LAS 1.<minor>: 1.3 appended the waveform start, 1.4 the
// extended VLRs and 64-bit counts.
int HeaderSizeForMinor(int minor);

// The header fields scanforge uses. ReadHeader fills those the reader needs (version, sizes,
// offsets, format, count, scale and offset); the writer sets them all.
struct Header {
  int version_minor = 2;
  uint16_t global_encoding = 0;
  uint16_t header_size = 0;
  uint32_t point_offset = 0;  // offset to point data
  int point_format = 0;
  uint16_t record_length = 0;
  // The 64-bit count in 1.4 (the legacy 32-bit count when the 64-bit one is 0), else legacy.
  uint64_t point_count = 0;
  std::array<uint64_t, 15> points_by_return{};
  std::array<double, 3> scale{1, 1, 1};
  std::array<double, 3> offset{};
  std::array<double, 3> min{};
  std::array<double, 3> max{};
  uint16_t creation_day = 0;  // day of the year, 1-366
  uint16_t creation_year = 0;
};

// Reads and checks the header of `source`: everything the reader relies on (version, format,
// record length, counts against the file size, scale and offset giving finite coordinates) is
// validated here, and errors name the file, the byte offset and the field.
absl::StatusOr<Header> ReadHeader(ByteSource& source);

// The header's bytes, HeaderSizeForMinor(version_minor) long, with the legacy counts derived
// from point_count as the 1.4 specification asks.
std::string EncodeHeader(const Header& header);

}  // namespace scanforge::las

#endif  // SCANFORGE_COMMON_FORMATS_LAS_LAS_HEADER_H_
