#include "common/util/file.h"

#include <fstream>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace scanforge {

absl::StatusOr<std::string> ReadFileToString(const std::string& path, absl::string_view what) {
  // One read into a buffer of the file's size: streaming into a stringstream regrows and copies
  // its buffer, twenty times slower on a 30 MB file.
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", what, " file ", path));
  const std::streamoff size = in.tellg();
  if (size < 0) return absl::UnavailableError(absl::StrCat("reading ", what, " file ", path));
  std::string bytes(static_cast<size_t>(size), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) return absl::UnavailableError(absl::StrCat("reading ", what, " file ", path));
  return bytes;
}

}  // namespace scanforge
