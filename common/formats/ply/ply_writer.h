#ifndef SCANFORGE_COMMON_FORMATS_PLY_PLY_WRITER_H_
#define SCANFORGE_COMMON_FORMATS_PLY_PLY_WRITER_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"

namespace scanforge {

struct PlyWriterOptions {
  enum class Encoding { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
  Encoding encoding = Encoding::kBinaryLittleEndian;
};

// Writes one PLY file of vertices holding every scan's points in world coordinates
// (ScanInfo::pose applied): double x, y, z (world coordinates need more than float's 24 bits),
// then float intensity, uchar red, green, blue and uchar classification when the first scan
// has them. The first scan fixes the properties: a later scan's missing ones are written 0 and
// extra ones dropped. The file grows at `path` + ".partial", whose vertex count is filled in
// and which replaces `path` when Finish succeeds. Ascii numbers are the shortest text that
// reads back to the same value.
absl::StatusOr<std::unique_ptr<PointWriter>> OpenPlyWriter(const std::string& path,
                                                           const PlyWriterOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_PLY_PLY_WRITER_H_
