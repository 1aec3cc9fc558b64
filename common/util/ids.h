#ifndef SCANFORGE_COMMON_UTIL_IDS_H_
#define SCANFORGE_COMMON_UTIL_IDS_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// A unique id that sorts by creation time: `prefix`, 12 hex digits of milliseconds since the
// epoch, 8 random hex digits. Listing keys in order lists objects oldest first.
std::string NewSortableId(absl::string_view prefix, int64_t now_ms);

// 128 bits from the kernel's CSPRNG as 32 hex digits: a secret (a token, a session id).
absl::StatusOr<std::string> RandomSecretHex();

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_IDS_H_
