#ifndef SCANFORGE_COMMON_FORMATS_PLY_PLY_READER_H_
#define SCANFORGE_COMMON_FORMATS_PLY_PLY_READER_H_

#include <memory>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"
#include "common/formats/point_reader.h"

namespace scanforge {

// Reads the vertices of a PLY file (ascii, binary_little_endian or binary_big_endian) as one
// scan named after the file stem with an identity pose. Vertices need x, y and z (any numeric
// type, any order); other elements (faces, cameras) before or after them and other vertex
// properties, lists included, are skipped by their declared types. Optional properties:
// - intensity or scalar_intensity: integers divided by their type's maximum, floats taken as
//   already in [0, 1] (clamped);
// - red, green and blue (all three): char/uchar as they are, short/ushort by their high byte,
//   floats as [0, 1] fractions, other integers clamped to 0-255;
// - classification, as an integer 0-255.
// Vertices with a non-finite coordinate (markers of missing returns) are skipped, so fewer
// points than ScanInfo::point_count may be read. Ascii items are one per line, as every writer
// puts them; errors give the line there and the byte offset in binary files.
absl::StatusOr<std::unique_ptr<PointReader>> OpenPlyReader(std::unique_ptr<ByteSource> source);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_PLY_PLY_READER_H_
