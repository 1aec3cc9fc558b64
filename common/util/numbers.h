#ifndef SCANFORGE_COMMON_UTIL_NUMBERS_H_
#define SCANFORGE_COMMON_UTIL_NUMBERS_H_

#include <cstdint>

#include "absl/strings/string_view.h"

namespace scanforge {

// The whole of `text` (surrounding spaces and a leading '+' allowed) as a finite number; false
// for anything else, "1.5m", "nan" and overflow included. Locale-independent.
bool ParseNumber(absl::string_view text, double* out);
bool ParseNumber(absl::string_view text, int64_t* out);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_NUMBERS_H_
