#ifndef SCANFORGE_COMMON_FORMATS_E57_PAGED_FILE_H_
#define SCANFORGE_COMMON_FORMATS_E57_PAGED_FILE_H_

// The E57 physical layer (ASTM E2807 §7): the file is a sequence of 1024-byte pages, each holding
// 1020 bytes of payload and a CRC-32C of them. The payloads, concatenated, form the "logical"
// byte space in which binary sections and the XML are laid out; offsets stored in the file are
// physical, lengths are logical.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/formats/byte_source.h"

namespace scanforge::e57 {

inline constexpr uint64_t kPageSize = 1024;
inline constexpr uint64_t kPagePayload = kPageSize - 4;

// CRC-32C (Castagnoli), the checksum of every page: by the CPU's instruction where it has one.
uint32_t Crc32c(absl::Span<const char> data);
// The same from tables, as on a CPU without the instruction.
uint32_t Crc32cWithoutInstruction(absl::Span<const char> data);

inline uint64_t LogicalToPhysical(uint64_t logical) {
  return logical / kPagePayload * kPageSize + logical % kPagePayload;
}
// nullopt for an offset that points into a page's checksum: no valid offset does.
inline std::optional<uint64_t> PhysicalToLogical(uint64_t physical) {
  if (physical % kPageSize >= kPagePayload) return std::nullopt;
  return physical / kPageSize * kPagePayload + physical % kPageSize;
}

// Logical reads from a paged file, every page's checksum verified as it is read.
class PagedReader {
 public:
  // Fails unless the source is a non-empty whole number of pages.
  static absl::StatusOr<std::unique_ptr<PagedReader>> Open(ByteSource* source);

  const std::string& name() const { return source_->name(); }
  uint64_t logical_size() const { return source_->size() / kPageSize * kPagePayload; }
  uint64_t physical_size() const { return source_->size(); }

  // Exactly out.size() logical bytes from `logical_offset`; OUT_OF_RANGE past the end, DATA_LOSS
  // naming the page when a checksum is wrong.
  absl::Status Read(uint64_t logical_offset, absl::Span<char> out);

 private:
  explicit PagedReader(ByteSource* source) : source_(source) {}
  absl::Status Verify(uint64_t page, const char* data) const;

  ByteSource* source_;
  std::vector<char> pages_;  // physical bytes of the pages one Read covers
  // Consecutive packets share their boundary page: keeping the last verified page saves reading
  // and checking it twice.
  uint64_t cached_page_ = UINT64_MAX;
  std::array<char, kPageSize> cached_{};
};

// Appends logical bytes to a new paged file, writing checksummed pages as they fill. Bytes
// already written can be patched (section headers and the file header are known last).
class PagedWriter {
 public:
  static absl::StatusOr<std::unique_ptr<PagedWriter>> Create(const std::string& path);
  ~PagedWriter();

  uint64_t logical_size() const { return logical_size_; }
  absl::Status Append(absl::Span<const char> data);
  absl::Status AppendZeros(size_t count);
  absl::Status Patch(uint64_t logical_offset, absl::Span<const char> data);
  // The physical length the file will have once Close() pads its last page.
  uint64_t physical_size_when_closed() const;
  // Pads the last page, writes every page and syncs the file to disk.
  absl::Status Close();

 private:
  PagedWriter(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  absl::Status FlushFullPages();
  absl::Status WritePages(uint64_t first_page, absl::Span<const char> payload);
  absl::Status PatchWrittenPage(uint64_t page, uint64_t at, absl::Span<const char> data);
  absl::Status IoError(const char* what, uint64_t physical_offset) const;

  std::string path_;
  int fd_;
  uint64_t logical_size_ = 0;
  // Payload not yet written: starts at the page `buffer_page_`; only its last page is partial.
  std::vector<char> buffer_;
  uint64_t buffer_page_ = 0;
  std::vector<char> out_;  // physical bytes being written
};

}  // namespace scanforge::e57

#endif  // SCANFORGE_COMMON_FORMATS_E57_PAGED_FILE_H_
