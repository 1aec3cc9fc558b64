#ifndef SCANFORGE_TOOLS_SIMULATE_LABEL_FILE_H_
#define SCANFORGE_TOOLS_SIMULATE_LABEL_FILE_H_

#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "tools/simulate/binary_file.h"
#include "tools/simulate/scan_sink.h"

namespace scanforge::simulate {

// labels.bin: the ground-truth label of every point, one byte each, in the order the points
// were written (scan by scan, block by block), after a 32-byte header:
//   char[8] "SFLABELS" | u32 version (1) | u32 scan count | u64 point count | u64 reserved (0)
// The counts are filled in by Finish; a file whose size is not 32 + point count is incomplete.
inline constexpr char kLabelFileMagic[8] = {'S', 'F', 'L', 'A', 'B', 'E', 'L', 'S'};
inline constexpr uint32_t kLabelFileVersion = 1;
inline constexpr size_t kLabelFileHeaderBytes = 32;

class LabelFileSink : public ScanSink {
 public:
  static absl::StatusOr<std::unique_ptr<LabelFileSink>> Create(const std::string& path);

  absl::Status BeginScan(const ScanInfo& scan) override;
  absl::Status Write(const PointBlock& block, absl::Span<const uint8_t> labels) override;
  absl::Status EndScan() override { return absl::OkStatus(); }
  absl::Status Finish() override;

 private:
  explicit LabelFileSink(std::unique_ptr<BinaryFile> file) : file_(std::move(file)) {}

  std::unique_ptr<BinaryFile> file_;
  uint32_t scans_ = 0;
  uint64_t points_ = 0;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_LABEL_FILE_H_
