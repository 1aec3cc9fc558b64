#include "common/util/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

absl::Status Errno(absl::string_view what, const std::string& path) {
  return absl::InternalError(absl::StrCat("cannot ", what, " ", path, ": ", std::strerror(errno)));
}

}  // namespace

absl::Status WriteFileAtomically(const std::string& path, absl::string_view contents, mode_t mode) {
  const std::string partial = path + ".partial";
  // O_EXCL after unlinking: a leftover partial file keeps its old mode, a new one gets `mode`.
  ::unlink(partial.c_str());
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) return Errno("create", partial);
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const absl::Status status = Errno("write", partial);
      ::close(fd);
      ::unlink(partial.c_str());
      return status;
    }
    written += static_cast<size_t>(n);
  }
  absl::Status status = ::fsync(fd) == 0 ? absl::OkStatus() : Errno("flush", partial);
  if (::close(fd) != 0 && status.ok()) status = Errno("close", partial);
  if (!status.ok()) {
    ::unlink(partial.c_str());
    return status;
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    status = Errno("rename to", path);
    ::unlink(partial.c_str());
    return status;
  }
  return absl::OkStatus();
}

}  // namespace scanforge
