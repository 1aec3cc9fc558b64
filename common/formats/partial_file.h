#ifndef SCANFORGE_COMMON_FORMATS_PARTIAL_FILE_H_
#define SCANFORGE_COMMON_FORMATS_PARTIAL_FILE_H_

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// An output file written as `<path>.partial` and renamed to `path` only by Commit, so nobody
// ever finds half a file at `path`. Destroyed without a successful Commit, it removes the
// partial file. Errors name the partial file and the system's reason.
class PartialFile {
 public:
  static absl::StatusOr<std::unique_ptr<PartialFile>> Create(const std::string& path);
  ~PartialFile();
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;

  absl::Status Write(absl::string_view bytes);
  // Overwrites bytes already written (a header's counts and bounds at the end); later writes
  // continue from the end.
  absl::Status WriteAt(uint64_t offset, absl::string_view bytes);
  // Flushes, fsyncs, closes and renames into place.
  absl::Status Commit();

 private:
  PartialFile(std::string path, std::FILE* file)
      : path_(std::move(path)), partial_(path_ + ".partial"), file_(file) {}
  absl::Status Error(absl::string_view what) const;

  const std::string path_;
  const std::string partial_;
  std::FILE* file_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_PARTIAL_FILE_H_
