#ifndef SCANFORGE_TOOLS_SIMULATE_SCAN_SINK_H_
#define SCANFORGE_TOOLS_SIMULATE_SCAN_SINK_H_

#include <cstdint>

#include "absl/status/status.h"
#include "absl/types/span.h"
#include "common/points/point_block.h"

namespace scanforge::simulate {

// Where a simulated survey goes, scan by scan and block by block, so nothing ever holds more
// than a few blocks: BeginScan, Write..., EndScan for each scan, then Finish once.
class ScanSink {
 public:
  virtual ~ScanSink() = default;
  virtual absl::Status BeginScan(const ScanInfo& scan) = 0;
  // Points in the scan frame; labels[i] is the ground-truth Label (labels.h) of block point i.
  virtual absl::Status Write(const PointBlock& block, absl::Span<const uint8_t> labels) = 0;
  virtual absl::Status EndScan() = 0;
  // After the last scan. Until it succeeds the outputs are incomplete.
  virtual absl::Status Finish() = 0;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SCAN_SINK_H_
