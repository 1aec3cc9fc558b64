#ifndef SCANFORGE_TESTS_SIMULATE_COLLECTING_SINK_H_
#define SCANFORGE_TESTS_SIMULATE_COLLECTING_SINK_H_

#include <cstdint>
#include <vector>

#include "common/points/point_block.h"
#include "tools/simulate/scan_sink.h"

namespace scanforge::simulate {

// Keeps whole scans in memory, for tests of small surveys; also records the largest block.
class CollectingSink : public ScanSink {
 public:
  struct Scan {
    ScanInfo info;
    PointBlock points;
    std::vector<uint8_t> labels;
    bool ended = false;
  };

  absl::Status BeginScan(const ScanInfo& info) override {
    scans.push_back({info, {}, {}, false});
    scans.back().points.Reset(info.fields);
    return absl::OkStatus();
  }
  absl::Status Write(const PointBlock& block, absl::Span<const uint8_t> labels) override {
    Scan& scan = scans.back();
    PointBlock& p = scan.points;
    p.x.insert(p.x.end(), block.x.begin(), block.x.end());
    p.y.insert(p.y.end(), block.y.begin(), block.y.end());
    p.z.insert(p.z.end(), block.z.begin(), block.z.end());
    p.intensity.insert(p.intensity.end(), block.intensity.begin(), block.intensity.end());
    p.row.insert(p.row.end(), block.row.begin(), block.row.end());
    p.column.insert(p.column.end(), block.column.begin(), block.column.end());
    scan.labels.insert(scan.labels.end(), labels.begin(), labels.end());
    largest_block = std::max(largest_block, block.size());
    return absl::OkStatus();
  }
  absl::Status EndScan() override {
    scans.back().ended = true;
    return absl::OkStatus();
  }
  absl::Status Finish() override {
    finished = true;
    return absl::OkStatus();
  }

  std::vector<Scan> scans;
  size_t largest_block = 0;
  bool finished = false;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TESTS_SIMULATE_COLLECTING_SINK_H_
