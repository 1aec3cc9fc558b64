#ifndef SCANFORGE_COMMON_FORMATS_PCD_PCD_HEADER_H_
#define SCANFORGE_COMMON_FORMATS_PCD_PCD_HEADER_H_

// The header of a PCD v0.7 file (Point Cloud Library): fields with their size, type and count,
// the cloud's shape and the data encoding.

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"

namespace scanforge::pcd {

enum class Data { kAscii, kBinary, kBinaryCompressed };

struct Field {
  std::string name;
  int size = 4;         // bytes per value: 1, 2, 4 or 8
  char type = 'F';      // 'I' signed, 'U' unsigned, 'F' floating point
  uint64_t count = 1;   // values per point
  uint64_t offset = 0;  // of its first value in a binary record
};

struct Header {
  std::vector<Field> fields;
  uint64_t width = 0;
  uint64_t height = 1;  // > 1 for an organized (gridded) cloud
  uint64_t points = 0;
  Data data = Data::kAscii;
  uint64_t record_size = 0;  // bytes per point in binary data
  uint64_t data_offset = 0;  // the byte after the DATA line
  int64_t data_line = 0;     // the line number of the first ascii point
};

// Reads and checks the header at the start of `source`: consistent FIELDS, SIZE, TYPE and
// COUNT, x, y and z present, POINTS = WIDTH * HEIGHT. Errors name the file and the line.
absl::StatusOr<Header> ReadHeader(ByteSource& source);

}  // namespace scanforge::pcd

#endif  // SCANFORGE_COMMON_FORMATS_PCD_PCD_HEADER_H_
