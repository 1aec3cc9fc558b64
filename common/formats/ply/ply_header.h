#ifndef SCANFORGE_COMMON_FORMATS_PLY_PLY_HEADER_H_
#define SCANFORGE_COMMON_FORMATS_PLY_PLY_HEADER_H_

// The PLY header: encoding, elements and their typed properties, shared by the PLY reader and
// writer.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/formats/byte_source.h"

namespace scanforge::ply {

enum class Encoding { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

int SizeOf(Type type);
// Both spellings of the specification: "uchar" and "uint8", "float" and "float32", ...
std::optional<Type> ParseType(absl::string_view name);

struct Property {
  std::string name;
  Type type = Type::kFloat32;      // of the value, or of each list item
  std::optional<Type> count_type;  // set for list properties
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  int line = 0;  // of the "element" line, for errors

  // Bytes per binary item, or nullopt when a list property makes items vary.
  std::optional<uint64_t> FixedSize() const;
};

struct Header {
  Encoding encoding = Encoding::kAscii;
  std::vector<Element> elements;
  uint64_t data_offset = 0;  // the byte after "end_header"'s newline
  int64_t data_line = 0;     // the line number of the first data line (ascii)
};

// Reads and checks the header at the start of `source`; errors name the file and the line.
absl::StatusOr<Header> ReadHeader(ByteSource& source);

}  // namespace scanforge::ply

#endif  // SCANFORGE_COMMON_FORMATS_PLY_PLY_HEADER_H_
