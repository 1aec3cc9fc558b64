#ifndef SCANFORGE_COMMON_UTIL_FILE_H_
#define SCANFORGE_COMMON_UTIL_FILE_H_

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// The whole file; NOT_FOUND naming `what` and the path when it cannot be read.
absl::StatusOr<std::string> ReadFileToString(const std::string& path, absl::string_view what);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_FILE_H_
