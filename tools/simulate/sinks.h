#ifndef SCANFORGE_TOOLS_SIMULATE_SINKS_H_
#define SCANFORGE_TOOLS_SIMULATE_SINKS_H_

#include <memory>
#include <vector>

#include "common/formats/point_reader.h"
#include "tools/simulate/scan_sink.h"

namespace scanforge::simulate {

// Feeds a survey to any point-cloud writer (E57, PTX, LAS, ... or the simulator's own binary):
// the points go to the writer, the labels are dropped (LabelFileSink keeps them).
class PointWriterSink : public ScanSink {
 public:
  explicit PointWriterSink(std::unique_ptr<PointWriter> writer) : writer_(std::move(writer)) {}

  absl::Status BeginScan(const ScanInfo& scan) override { return writer_->BeginScan(scan); }
  absl::Status Write(const PointBlock& block, absl::Span<const uint8_t>) override {
    return writer_->Write(block);
  }
  absl::Status EndScan() override { return absl::OkStatus(); }
  absl::Status Finish() override { return writer_->Finish(); }

 private:
  std::unique_ptr<PointWriter> writer_;
};

// Sends every call to each of `sinks` in turn (not owned); the first error stops it.
class TeeSink : public ScanSink {
 public:
  explicit TeeSink(std::vector<ScanSink*> sinks) : sinks_(std::move(sinks)) {}

  absl::Status BeginScan(const ScanInfo& scan) override;
  absl::Status Write(const PointBlock& block, absl::Span<const uint8_t> labels) override;
  absl::Status EndScan() override;
  absl::Status Finish() override;

 private:
  std::vector<ScanSink*> sinks_;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SINKS_H_
