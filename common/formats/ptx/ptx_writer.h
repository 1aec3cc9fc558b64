#ifndef SCANFORGE_COMMON_FORMATS_PTX_PTX_WRITER_H_
#define SCANFORGE_COMMON_FORMATS_PTX_PTX_WRITER_H_

// Writes PTX (see ptx_reader.h for the layout), one section per scan, points in the scan's own
// frame and the pose as the section's 4x4. The axis lines repeat the 4x4's rotation rows; the
// position line is ScanInfo::origin when set, else the pose's translation (the PTX reader takes
// the origin from the 4x4, so an origin away from the translation does not read back).
//
// - A scan whose ScanInfo has kFieldRowColumn and a grid (rows, columns > 0) is written as that
//   grid: its points must come column by column, rows ascending (as the PTX reader returns them),
//   and the cells without a point are written as placeholders.
// - Any other scan is written as 1 row of as many columns as it has points. Its points are held in
//   a spool file beside the output (`path.partial.spool`) until the scan ends, because the count
//   comes first in the header.
// - Every point has an intensity (0.5 where the block has none) and colour when the ScanInfo has
//   kFieldColor (then every block must carry it).
//
// Precision: coordinates with 4 decimals (0.1 mm, so within 0.05 mm), intensity with 5 (within
// 5e-6, which keeps 16-bit intensities apart), the header's numbers exactly (shortest round-trip
// form). A point that rounds to 0 0 0 is read back as a placeholder.
//
// The file is written as `path.partial` and renamed to `path` by Finish.

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"

namespace scanforge {

absl::StatusOr<std::unique_ptr<PointWriter>> OpenPtxWriter(const std::string& path);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_PTX_PTX_WRITER_H_
