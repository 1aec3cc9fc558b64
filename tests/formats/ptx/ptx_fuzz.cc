// Any bytes through the PTX reader: every scan, every block. Errors are expected; crashes, hangs
// and allocations sized by the header are not.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/formats/ptx/ptx_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  absl::StatusOr<std::unique_ptr<scanforge::PointReader>> reader = scanforge::OpenPtxReader(
      scanforge::MemorySource(std::string(reinterpret_cast<const char*>(data), size)));
  if (!reader.ok()) return 0;
  scanforge::PointBlock block;
  while (true) {
    absl::StatusOr<std::optional<scanforge::ScanInfo>> scan = (*reader)->NextScan();
    if (!scan.ok() || !*scan) return 0;
    while (true) {
      absl::StatusOr<size_t> n = (*reader)->Read(1024, &block);
      if (!n.ok()) return 0;
      if (*n == 0) break;
    }
  }
}
