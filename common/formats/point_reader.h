#ifndef SCANFORGE_COMMON_FORMATS_POINT_READER_H_
#define SCANFORGE_COMMON_FORMATS_POINT_READER_H_

#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "common/points/point_block.h"

namespace scanforge {

// Reads a point-cloud file scan by scan, block by block, in bounded memory whatever the file
// size. Errors name the file and the byte offset (binary) or line (text) at fault.
class PointReader {
 public:
  virtual ~PointReader() = default;

  // The next scan's metadata, or nullopt after the last. Points of the previous scan that were
  // not read are skipped.
  virtual absl::StatusOr<std::optional<ScanInfo>> NextScan() = 0;
  // Up to `max_points` points of the current scan into `block` (reset first, fields as the
  // scan's). Returns how many; 0 at the end of the scan.
  virtual absl::StatusOr<size_t> Read(size_t max_points, PointBlock* block) = 0;
};

// Writes scans into a file. Formats that hold one cloud (LAS, PLY, PCD, XYZ) write every scan
// transformed into the world frame; E57 and PTX keep scans and poses.
class PointWriter {
 public:
  virtual ~PointWriter() = default;
  virtual absl::Status BeginScan(const ScanInfo& scan) = 0;
  virtual absl::Status Write(const PointBlock& block) = 0;
  // Ends the last scan and the file. Until it succeeds the file is incomplete.
  virtual absl::Status Finish() = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_POINT_READER_H_
