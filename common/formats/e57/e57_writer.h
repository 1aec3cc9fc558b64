#ifndef SCANFORGE_COMMON_FORMATS_E57_E57_WRITER_H_
#define SCANFORGE_COMMON_FORMATS_E57_E57_WRITER_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"

namespace scanforge {

struct E57WriterOptions {
  enum class Coordinates {
    kFloat,
    kDouble,
    kScaledInteger
  } coordinates = Coordinates::kScaledInteger;
  double scale = 0.0001;  // metres per unit for scaled ints
};

// Writes an ASTM E57 file (E2807), one data3D entry per scan with its pose, name and guid (one is
// made up when the scan has none). Points are stored in the scan's frame: cartesianX/Y/Z in the
// chosen encoding (scaled integers are 32-bit, so they reach +-2^31 * scale from the scanner),
// cartesianInvalidState, intensity as a single-precision Float in [0, 1], colour as 8-bit
// integers, row/column indices. Memory per scan is about one 64 KiB packet; the file is written
// as `path + ".partial"` and renamed to `path` by a successful Finish().
absl::StatusOr<std::unique_ptr<PointWriter>> OpenE57Writer(const std::string& path,
                                                           const E57WriterOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_E57_E57_WRITER_H_
