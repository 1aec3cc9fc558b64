#ifndef SCANFORGE_COMMON_FORMATS_BYTE_SOURCE_H_
#define SCANFORGE_COMMON_FORMATS_BYTE_SOURCE_H_

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/types/span.h"

namespace scanforge {

// Random-access bytes a reader parses: a file, or memory (tests, fuzzers, uploaded blobs).
// Readers never assume the whole input fits in memory.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // What errors call the input (a path, "memory").
  virtual const std::string& name() const = 0;
  virtual uint64_t size() const = 0;
  // Fills `out` from `offset`; OUT_OF_RANGE naming the offset when the input ends first.
  virtual absl::Status ReadAt(uint64_t offset, absl::Span<char> out) = 0;
};

absl::StatusOr<std::unique_ptr<ByteSource>> OpenFileSource(const std::string& path);
std::unique_ptr<ByteSource> MemorySource(std::string data, std::string name = "memory");

// Sequential buffered reading over a ByteSource, for text and stream formats.
class ByteStream {
 public:
  // The buffer is never larger than the input needs (small inputs, fuzzing stay cheap).
  explicit ByteStream(ByteSource* source, size_t buffer_bytes = 4 << 20)
      : source_(source),
        buffer_(static_cast<size_t>(std::min<uint64_t>(buffer_bytes, source->size() + 1))) {}

  uint64_t offset() const { return offset_; }
  bool at_end() const { return offset_ >= source_->size(); }
  // Exactly out.size() bytes, or OUT_OF_RANGE naming the offset.
  absl::Status Read(absl::Span<char> out);
  // The next line without its "\n" or "\r\n"; false at the end of input. The view stays valid
  // until the next call. Lines longer than the buffer are an error.
  absl::StatusOr<bool> ReadLine(absl::string_view* line);
  void Seek(uint64_t offset);

 private:
  absl::Status Fill();

  ByteSource* source_;
  std::vector<char> buffer_;
  size_t begin_ = 0;  // unread bytes are buffer_[begin_, end_)
  size_t end_ = 0;
  uint64_t offset_ = 0;  // input offset of buffer_[begin_]
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_BYTE_SOURCE_H_
