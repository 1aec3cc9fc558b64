#ifndef SCANFORGE_COMMON_FORMATS_XYZ_XYZ_READER_H_
#define SCANFORGE_COMMON_FORMATS_XYZ_XYZ_READER_H_

// XYZ and PTS: one point per line, "x y z", "x y z i", "x y z r g b" or "x y z i r g b".
//
// - Values are separated by ';' if the first point line has one, else by ',' if it has one, else
//   by spaces and tabs; spaces and tabs may also surround ';' and ','. (Trying ';' first lets
//   "1,5;2,5;3,5" fail as decimal commas rather than read as six values.)
// - Lines whose first non-blank characters are "#" or "//" are comments; blank lines are skipped.
// - A first line holding a single whole number is a PTS count line: the scan's point_count, which
//   the points must then match.
// - Colours are whole numbers in [0, 255]; intensities are mapped to [0, 1] by XyzIntensity.
//
// One scan per file: named after the input's stem, identity pose, no origin, no grid.
// Errors name the input and the line: "cloud.xyz: line 17: ...".

#include <cstdint>
#include <memory>
#include <optional>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"
#include "common/formats/point_reader.h"

namespace scanforge {

enum class XyzLayout {
  kXyz,                // x y z
  kXyzIntensity,       // x y z i
  kXyzColor,           // x y z r g b
  kXyzIntensityColor,  // x y z i r g b
};

// How intensity values map to [0, 1]. A value outside the chosen range is an error, not clamped.
enum class XyzIntensity {
  // PTS files (with a count line): kPts. Others: the narrowest range holding the first
  // kXyzIntensityProbe intensities (kUnit, k8Bit, k16Bit, or kPts when some are negative), so the
  // choice is the same however the file is read.
  kAuto,
  kUnit,   // [0, 1], as is
  k8Bit,   // [0, 255] / 255
  k16Bit,  // [0, 65535] / 65535
  kPts,    // Leica PTS, [-2048, 2047]: (i + 2048) / 4095
};

inline constexpr int kXyzIntensityProbe = 65536;

struct XyzReaderOptions {
  // The column layout; detected from the number of values on the first point line unless set.
  std::optional<XyzLayout> layout;
  XyzIntensity intensity = XyzIntensity::kAuto;
};

absl::StatusOr<std::unique_ptr<PointReader>> OpenXyzReader(std::unique_ptr<ByteSource> source,
                                                           const XyzReaderOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_XYZ_XYZ_READER_H_
