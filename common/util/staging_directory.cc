#include "common/util/staging_directory.h"

#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "common/util/atomic_file.h"
#include "common/util/ids.h"

namespace scanforge {

namespace fs = std::filesystem;

absl::StatusOr<StagingDirectory> StagingDirectory::Create(const std::string& out_dir,
                                                          absl::string_view tag) {
  std::error_code error;
  fs::create_directories(out_dir, error);
  if (error) return absl::UnavailableError(absl::StrCat(out_dir, ": ", error.message()));
  absl::StatusOr<ScopedDirectory> dir = ScopedDirectory::Create(
      (fs::path(out_dir) /
       absl::StrCat(".", tag, "-", NewSortableId("", absl::ToUnixMillis(absl::Now()))))
          .string());
  if (!dir.ok()) return dir.status();
  StagingDirectory staging;
  staging.out_ = out_dir;
  staging.dir_ = *std::move(dir);
  return staging;
}

absl::Status StagingDirectory::Write(absl::string_view name, absl::string_view bytes) {
  files_.emplace_back(name);
  return WriteFileAtomically(Path(name), bytes, 0644);
}

std::string StagingDirectory::Add(absl::string_view name) {
  files_.emplace_back(name);
  return Path(name);
}

absl::Status StagingDirectory::Publish() {
  for (const std::string& name : files_) {
    std::error_code error;
    fs::rename(Path(name), fs::path(out_) / name, error);
    if (error) {
      return absl::UnavailableError(absl::StrCat("publishing ", name, ": ", error.message()));
    }
  }
  return absl::OkStatus();
}

}  // namespace scanforge
