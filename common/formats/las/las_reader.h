#ifndef SCANFORGE_COMMON_FORMATS_LAS_LAS_READER_H_
#define SCANFORGE_COMMON_FORMATS_LAS_LAS_READER_H_

#include <memory>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"
#include "common/formats/point_reader.h"

namespace scanforge {

// Reads ASPRS LAS 1.0-1.4, point data formats 0-10 (waveform packets and extra bytes are
// skipped), as one scan named after the file stem with an identity pose. Every point carries
// intensity (the 16-bit value / 65535) and classification (the low 5 bits in formats 0-5, the
// byte in 6-10); formats with RGB add colour. LAS colour is meant to be 16-bit, yet many
// writers store 8-bit values unscaled: when no red, green or blue value in the file exceeds
// 255 the values are taken as 8-bit, otherwise the high byte is used. Deciding that may read
// every record once before the first block (it stops at the first value above 255, so real
// 16-bit files pay only for a few records). LAZ is rejected.
absl::StatusOr<std::unique_ptr<PointReader>> OpenLasReader(std::unique_ptr<ByteSource> source);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_LAS_LAS_READER_H_
