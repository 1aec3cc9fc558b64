#ifndef SCANFORGE_SERVICES_CHECKSUM_CHECKSUM_H_
#define SCANFORGE_SERVICES_CHECKSUM_CHECKSUM_H_

#include <functional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/store/store.h"
#include "scanforge/v1/checksum.pb.h"

namespace scanforge {

struct ChecksumMonitor {
  std::function<void(double fraction, const std::string& message)> progress =
      [](double, const std::string&) {};
  std::function<absl::Status()> check_stop = [] { return absl::OkStatus(); };
};

// Reads each blob end to end and compares its size and sha256 with what was recorded at upload.
// A blob that cannot be read is reported, not an error; an error is only a stop request.
absl::StatusOr<v1::ChecksumReport> CheckBlobs(Store& store, absl::Span<const std::string> blob_ids,
                                              const ChecksumMonitor& monitor);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_CHECKSUM_CHECKSUM_H_
