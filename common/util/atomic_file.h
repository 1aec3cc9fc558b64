#ifndef SCANFORGE_COMMON_UTIL_ATOMIC_FILE_H_
#define SCANFORGE_COMMON_UTIL_ATOMIC_FILE_H_

#include <sys/types.h>

#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// Writes `contents` to `path` through `<path>.partial` and a rename, so a reader (a script
// polling for a port file, a gateway reading its tokens) sees the whole file or none. The file
// is created with `mode` (before the umask), never wider, even for a moment.
absl::Status WriteFileAtomically(const std::string& path, absl::string_view contents, mode_t mode);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_ATOMIC_FILE_H_
