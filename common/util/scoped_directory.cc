#include "common/util/scoped_directory.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"

namespace scanforge {

absl::StatusOr<ScopedDirectory> ScopedDirectory::Create(std::string path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) return absl::UnavailableError(absl::StrCat(path, ": ", error.message()));
  return ScopedDirectory(std::move(path));
}

absl::StatusOr<ScopedDirectory> ScopedDirectory::CreateTemporary(absl::string_view prefix) {
  static std::atomic<uint64_t> counter{0};
  std::error_code error;
  const std::filesystem::path base = std::filesystem::temp_directory_path(error);
  if (error) return absl::UnavailableError(absl::StrCat("temporary directory: ", error.message()));
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path path =
        base / absl::StrCat(prefix, getpid(), "-", counter.fetch_add(1));
    if (std::filesystem::create_directory(path, error)) return ScopedDirectory(path.string());
    if (error) return absl::UnavailableError(absl::StrCat(path.string(), ": ", error.message()));
  }
  return absl::UnavailableError(absl::StrCat("no free temporary directory name ", prefix));
}

ScopedDirectory::ScopedDirectory(ScopedDirectory&& other) noexcept : path_(std::move(other.path_)) {
  other.path_.clear();
}

ScopedDirectory& ScopedDirectory::operator=(ScopedDirectory&& other) noexcept {
  if (this != &other) {
    Remove();
    path_ = std::move(other.path_);
    other.path_.clear();
  }
  return *this;
}

ScopedDirectory::~ScopedDirectory() { Remove(); }

std::string ScopedDirectory::Path(absl::string_view name) const {
  return (std::filesystem::path(path_) / std::string(name)).string();
}

void ScopedDirectory::Remove() {
  if (path_.empty()) return;
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
  path_.clear();
}

}  // namespace scanforge
