#ifndef SCANFORGE_COMMON_FORMATS_E57_E57_READER_H_
#define SCANFORGE_COMMON_FORMATS_E57_E57_READER_H_

#include <memory>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"
#include "common/formats/point_reader.h"

namespace scanforge {

// Reads an ASTM E57 file (E2807): one ScanInfo per data3D entry, its pose kept; points in the
// scan's own frame, spherical coordinates converted to Cartesian, points marked invalid skipped,
// intensity normalised to [0, 1] and colour to 8 bits by the limits the file gives. Opening
// checks the header and the XML; each scan's binary section is checked when NextScan reaches it.
absl::StatusOr<std::unique_ptr<PointReader>> OpenE57Reader(std::unique_ptr<ByteSource> source);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_E57_E57_READER_H_
