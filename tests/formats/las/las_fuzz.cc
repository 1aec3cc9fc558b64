// Feeds arbitrary bytes to the LAS reader and reads everything it accepts. Errors are expected;
// crashes, sanitizer reports and hangs are the bugs.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/formats/las/las_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  absl::StatusOr<std::unique_ptr<scanforge::PointReader>> reader = scanforge::OpenLasReader(
      scanforge::MemorySource(std::string(reinterpret_cast<const char*>(data), size), "fuzz.las"));
  if (!reader.ok()) return 0;
  scanforge::PointBlock block;
  while (true) {
    absl::StatusOr<std::optional<scanforge::ScanInfo>> scan = (*reader)->NextScan();
    if (!scan.ok() || !scan->has_value()) return 0;
    while (true) {
      absl::StatusOr<size_t> n = (*reader)->Read(4096, &block);
      if (!n.ok() || *n == 0) break;
    }
  }
}
