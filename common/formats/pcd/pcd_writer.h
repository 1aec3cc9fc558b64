#ifndef SCANFORGE_COMMON_FORMATS_PCD_PCD_WRITER_H_
#define SCANFORGE_COMMON_FORMATS_PCD_PCD_WRITER_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"

namespace scanforge {

struct PcdWriterOptions {
  bool binary = true;  // DATA binary, else ascii
};

// Writes one unorganized PCD v0.7 cloud holding every scan's points in world coordinates
// (ScanInfo::pose applied), laid out as PCL's own point types so that pcl::io::loadPCDFile
// fills them: x y z as F 4 (float, as PointXYZ holds them: about 0.1 mm steps at 1 km, 6 cm
// at 1000 km from the origin, so prefer LAS or PLY for georeferenced clouds), intensity F 4,
// rgb U 4 packed 0xFFRRGGBB as PCL 1.13 writes it, classification U 1, the last three when the
// first scan has them. The first scan fixes the fields: a later scan's missing ones are written
// 0 and extra ones dropped. The file grows at `path` + ".partial", whose WIDTH and POINTS are
// filled in and which replaces `path` when Finish succeeds.
absl::StatusOr<std::unique_ptr<PointWriter>> OpenPcdWriter(const std::string& path,
                                                           const PcdWriterOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_PCD_PCD_WRITER_H_
