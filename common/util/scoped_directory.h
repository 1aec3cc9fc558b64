#ifndef SCANFORGE_COMMON_UTIL_SCOPED_DIRECTORY_H_
#define SCANFORGE_COMMON_UTIL_SCOPED_DIRECTORY_H_

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// A directory that is removed, with everything in it, when this object goes: a job's spool, a
// cache's scratch files. Movable, not copyable.
class ScopedDirectory {
 public:
  // Creates `path` (and its parents); UNAVAILABLE naming it if that fails.
  static absl::StatusOr<ScopedDirectory> Create(std::string path);
  // A new directory under the system's temporary directory, named `prefix` + a unique suffix.
  static absl::StatusOr<ScopedDirectory> CreateTemporary(absl::string_view prefix);

  ScopedDirectory() = default;
  ScopedDirectory(ScopedDirectory&& other) noexcept;
  ScopedDirectory& operator=(ScopedDirectory&& other) noexcept;
  ScopedDirectory(const ScopedDirectory&) = delete;
  ScopedDirectory& operator=(const ScopedDirectory&) = delete;
  ~ScopedDirectory();

  const std::string& path() const { return path_; }
  // `name` inside the directory.
  std::string Path(absl::string_view name) const;
  // Keeps the directory: it is no longer removed (a staging directory whose files were moved on).
  void Release() { path_.clear(); }

 private:
  explicit ScopedDirectory(std::string path) : path_(std::move(path)) {}
  void Remove();

  std::string path_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_SCOPED_DIRECTORY_H_
