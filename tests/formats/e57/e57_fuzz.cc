// Fuzz target: any bytes through the E57 reader, every scan and point read. Errors are expected;
// crashes, sanitizer reports, hangs and unbounded allocations are not.
//
// Almost every mutation breaks a page checksum, which stops the reader at its first page: each
// input whose size is whole pages is therefore read a second time with its checksums made good,
// so that mutations reach the header, XML and packet parsers behind them.

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/formats/byte_source.h"
#include "common/formats/e57/byte_order.h"
#include "common/formats/e57/e57_reader.h"
#include "common/formats/e57/paged_file.h"

namespace {

void ReadEverything(std::string bytes) {
  absl::StatusOr<std::unique_ptr<scanforge::PointReader>> reader =
      scanforge::OpenE57Reader(scanforge::MemorySource(std::move(bytes)));
  if (!reader.ok()) return;
  scanforge::PointBlock block;
  while (true) {
    absl::StatusOr<std::optional<scanforge::ScanInfo>> scan = (*reader)->NextScan();
    if (!scan.ok() || !scan->has_value()) return;
    while (true) {
      absl::StatusOr<size_t> n = (*reader)->Read(1000, &block);
      if (!n.ok() || *n == 0) break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace e57 = scanforge::e57;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  ReadEverything(bytes);
  if (size == 0 || size % e57::kPageSize != 0) return 0;
  for (size_t page = 0; page < size; page += e57::kPageSize) {
    e57::StoreBig32(bytes.data() + page + e57::kPagePayload,
                    e57::Crc32c(absl::MakeConstSpan(bytes.data() + page, e57::kPagePayload)));
  }
  ReadEverything(std::move(bytes));
  return 0;
}
