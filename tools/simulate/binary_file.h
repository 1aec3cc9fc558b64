#ifndef SCANFORGE_TOOLS_SIMULATE_BINARY_FILE_H_
#define SCANFORGE_TOOLS_SIMULATE_BINARY_FILE_H_

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace scanforge::simulate {

// A binary output file written front to back, with header fields patched in place once the
// counts are known. Little-endian, the host order on every platform scanforge builds for.
// Errors name the path and the reason.
class BinaryFile {
 public:
  static absl::StatusOr<std::unique_ptr<BinaryFile>> Create(const std::string& path);
  ~BinaryFile();  // closes without reporting; call Close() to know the data reached the disk
  BinaryFile(const BinaryFile&) = delete;
  BinaryFile& operator=(const BinaryFile&) = delete;

  absl::Status Write(const void* data, size_t size);
  template <typename T>
  absl::Status WriteValue(const T& value) {
    return Write(&value, sizeof(T));
  }
  // Overwrites bytes at `offset` (already written) and carries on at the end.
  absl::Status Patch(uint64_t offset, const void* data, size_t size);
  absl::Status Close();
  const std::string& path() const { return path_; }

 private:
  BinaryFile(std::string path, std::FILE* file) : path_(std::move(path)), file_(file) {}
  absl::Status Error(const char* action) const;

  std::string path_;
  std::FILE* file_;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_BINARY_FILE_H_
