#ifndef SCANFORGE_COMMON_FORMATS_LAS_LAS_WRITER_H_
#define SCANFORGE_COMMON_FORMATS_LAS_LAS_WRITER_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"

namespace scanforge {

struct LasWriterOptions {
  // 0-3 (LAS 1.2 and later) or 6-8 (LAS 1.4 only): 1, 3, 6-8 carry a GPS time (written 0),
  // 2, 3, 7, 8 RGB, 8 near infrared (written 0).
  int point_format = 3;
  int minor_version = 2;  // 2, 3 or 4
  // Metres per stored integer step, on every axis. With a 32-bit record the file holds points
  // within about +-214 km of the offset (the first point) at 0.0001.
  double scale = 0.0001;
};

// Writes one LAS file holding every scan's points in world coordinates (ScanInfo::pose
// applied). Intensity is stored as round(intensity * 65535), colour as value * 257 (so 255
// stays full scale in 16 bits), classification as given (classes above 31 need formats 6-8).
// Each point is a single return. The file grows at `path` + ".partial" and replaces `path`
// only when Finish succeeds, with counts, counts by return and bounds filled in.
absl::StatusOr<std::unique_ptr<PointWriter>> OpenLasWriter(const std::string& path,
                                                           const LasWriterOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_LAS_LAS_WRITER_H_
