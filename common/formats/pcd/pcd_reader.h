#ifndef SCANFORGE_COMMON_FORMATS_PCD_PCD_READER_H_
#define SCANFORGE_COMMON_FORMATS_PCD_PCD_READER_H_

#include <memory>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"
#include "common/formats/point_reader.h"

namespace scanforge {

// Reads a PCD v0.7 file (ascii, binary or binary_compressed) as one scan named after the file
// stem with an identity pose; VIEWPOINT is not turned into a pose or origin. Fields used:
// x, y, z (required), intensity (floats taken as [0, 1], clamped; integers divided by their
// type's maximum), rgb or rgba (4 bytes packed as 0xAARRGGBB, whether typed U or F; ascii
// values may be the integer or the float spelling) and classification. Other fields, arrays
// and PCL's "_" padding are skipped by SIZE * COUNT. An organized cloud (HEIGHT > 1) reports
// its grid in ScanInfo::rows/columns and each point's row and column. Points with a non-finite
// coordinate (PCL's invalid points) are skipped, so fewer than ScanInfo::point_count may be
// read. binary_compressed data is decompressed whole into memory (its column layout needs all
// of it), at most 88 times its compressed size; ascii and binary stream in bounded memory.
absl::StatusOr<std::unique_ptr<PointReader>> OpenPcdReader(std::unique_ptr<ByteSource> source);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_PCD_PCD_READER_H_
