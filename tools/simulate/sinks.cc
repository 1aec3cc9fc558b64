#include "tools/simulate/sinks.h"

namespace scanforge::simulate {

absl::Status TeeSink::BeginScan(const ScanInfo& scan) {
  for (ScanSink* sink : sinks_) {
    if (absl::Status status = sink->BeginScan(scan); !status.ok()) return status;
  }
  return absl::OkStatus();
}

absl::Status TeeSink::Write(const PointBlock& block, absl::Span<const uint8_t> labels) {
  for (ScanSink* sink : sinks_) {
    if (absl::Status status = sink->Write(block, labels); !status.ok()) return status;
  }
  return absl::OkStatus();
}

absl::Status TeeSink::EndScan() {
  for (ScanSink* sink : sinks_) {
    if (absl::Status status = sink->EndScan(); !status.ok()) return status;
  }
  return absl::OkStatus();
}

absl::Status TeeSink::Finish() {
  for (ScanSink* sink : sinks_) {
    if (absl::Status status = sink->Finish(); !status.ok()) return status;
  }
  return absl::OkStatus();
}

}  // namespace scanforge::simulate
