#ifndef SCANFORGE_COMMON_FORMATS_XYZ_XYZ_WRITER_H_
#define SCANFORGE_COMMON_FORMATS_XYZ_XYZ_WRITER_H_

// Writes XYZ: one cloud, every scan's points transformed to the world with its pose, one point a
// line as "x y z [i] [r g b]".
//
// Precision: coordinates with 4 decimals (0.1 mm, so within 0.05 mm), intensity in [0, 1] with 5
// (within 5e-6, which keeps 16-bit intensities apart), colour as whole numbers.
//
// The file is written as `path.partial` and renamed to `path` by Finish.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"

namespace scanforge {

struct XyzWriterOptions {
  // The columns after x y z: kFieldIntensity and/or kFieldColor. Unset: those the first scan has.
  // The layout is the file's, so every scan (and block) must then have them.
  std::optional<uint32_t> columns;
  char separator = ' ';  // ' ', '\t', ',' or ';'
};

absl::StatusOr<std::unique_ptr<PointWriter>> OpenXyzWriter(const std::string& path,
                                                           const XyzWriterOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_XYZ_XYZ_WRITER_H_
