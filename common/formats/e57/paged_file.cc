#include "common/formats/e57/paged_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/formats/e57/byte_order.h"

namespace scanforge::e57 {
namespace {

// Slice-by-8 tables: eight bytes per step keeps checksumming well below the cost of decoding.
struct CrcTables {
  uint32_t t[8][256];
  constexpr CrcTables() : t{} {
    constexpr uint32_t kPolynomial = 0x82F63B78;  // Castagnoli, bit-reversed
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t crc = i;
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ ((crc & 1) ? kPolynomial : 0);
      t[0][i] = crc;
    }
    for (uint32_t i = 0; i < 256; ++i) {
      for (int s = 1; s < 8; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xff];
    }
  }
};
constexpr CrcTables kCrc;

// Pages are written in batches of this many so that writes are few and large.
constexpr size_t kWriteBatchPages = 64;

uint32_t Crc32cTables(const uint8_t* p, size_t n) {
  uint32_t crc = 0xffffffff;
  while (n >= 8) {
    const uint32_t lo = LoadLittle<uint32_t>(p) ^ crc;
    const uint32_t hi = LoadLittle<uint32_t>(p + 4);
    crc = kCrc.t[7][lo & 0xff] ^ kCrc.t[6][(lo >> 8) & 0xff] ^ kCrc.t[5][(lo >> 16) & 0xff] ^
          kCrc.t[4][lo >> 24] ^ kCrc.t[3][hi & 0xff] ^ kCrc.t[2][(hi >> 8) & 0xff] ^
          kCrc.t[1][(hi >> 16) & 0xff] ^ kCrc.t[0][hi >> 24];
    p += 8;
    n -= 8;
  }
  while (n-- > 0) crc = (crc >> 8) ^ kCrc.t[0][(crc ^ *p++) & 0xff];
  return crc ^ 0xffffffff;
}

#if defined(__x86_64__)
// SSE 4.2's crc32 instruction computes CRC-32C itself, 8 bytes a step: several times the
// tables' speed, and every page of an E57 read or written passes through here.
__attribute__((target("sse4.2"))) uint32_t Crc32cInstruction(const uint8_t* p, size_t n) {
  uint64_t crc = 0xffffffff;
  for (; n >= 8; p += 8, n -= 8) crc = __builtin_ia32_crc32di(crc, LoadLittle<uint64_t>(p));
  uint32_t crc32 = static_cast<uint32_t>(crc);
  while (n-- > 0) crc32 = __builtin_ia32_crc32qi(crc32, *p++);
  return crc32 ^ 0xffffffff;
}
#endif

}  // namespace

uint32_t Crc32c(absl::Span<const char> data) {
  const auto* p = reinterpret_cast<const uint8_t*>(data.data());
#if defined(__x86_64__)
  static const bool instruction = __builtin_cpu_supports("sse4.2");
  if (instruction) return Crc32cInstruction(p, data.size());
#endif
  return Crc32cTables(p, data.size());
}

uint32_t Crc32cWithoutInstruction(absl::Span<const char> data) {
  return Crc32cTables(reinterpret_cast<const uint8_t*>(data.data()), data.size());
}

absl::StatusOr<std::unique_ptr<PagedReader>> PagedReader::Open(ByteSource* source) {
  if (source->size() == 0 || source->size() % kPageSize != 0) {
    return absl::InvalidArgumentError(absl::StrCat(source->name(), ": size ", source->size(),
                                                   " is not a whole number of ", kPageSize,
                                                   "-byte pages (truncated or not E57)"));
  }
  return std::unique_ptr<PagedReader>(new PagedReader(source));
}

absl::Status PagedReader::Verify(uint64_t page, const char* data) const {
  const uint32_t computed = Crc32c(absl::MakeConstSpan(data, kPagePayload));
  const uint32_t stored = LoadBig32(data + kPagePayload);
  if (computed == stored) return absl::OkStatus();
  return absl::DataLossError(absl::StrFormat(
      "%s: page %d (byte offset %d): CRC-32C mismatch (stored 0x%08x, computed 0x%08x)",
      source_->name(), page, page * kPageSize, stored, computed));
}

absl::Status PagedReader::Read(uint64_t logical_offset, absl::Span<char> out) {
  if (out.empty()) return absl::OkStatus();
  if (logical_offset > logical_size() || out.size() > logical_size() - logical_offset) {
    return absl::OutOfRangeError(
        absl::StrCat(name(), ": byte offset ", LogicalToPhysical(logical_offset), ": ", out.size(),
                     " bytes needed but the file ends first (", physical_size(), " bytes)"));
  }
  uint64_t page = logical_offset / kPagePayload;
  const uint64_t last_page = (logical_offset + out.size() - 1) / kPagePayload;
  size_t in_page = logical_offset % kPagePayload;
  size_t done = 0;
  if (page == cached_page_) {
    const size_t take = std::min<size_t>(out.size(), kPagePayload - in_page);
    std::memcpy(out.data(), cached_.data() + in_page, take);
    done = take;
    in_page = 0;
    ++page;
  }
  if (page > last_page) return absl::OkStatus();
  const uint64_t count = last_page - page + 1;
  pages_.resize(count * kPageSize);
  if (absl::Status s = source_->ReadAt(page * kPageSize, absl::MakeSpan(pages_)); !s.ok()) {
    return s;
  }
  for (uint64_t i = 0; i < count; ++i) {
    const char* data = pages_.data() + i * kPageSize;
    if (absl::Status s = Verify(page + i, data); !s.ok()) return s;
    const size_t take = std::min<size_t>(out.size() - done, kPagePayload - in_page);
    std::memcpy(out.data() + done, data + in_page, take);
    done += take;
    in_page = 0;
  }
  cached_page_ = last_page;
  std::memcpy(cached_.data(), pages_.data() + (count - 1) * kPageSize, kPageSize);
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<PagedWriter>> PagedWriter::Create(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    return absl::PermissionDeniedError(
        absl::StrCat(path, ": cannot create: ", std::strerror(errno)));
  }
  return std::unique_ptr<PagedWriter>(new PagedWriter(path, fd));
}

PagedWriter::~PagedWriter() {
  if (fd_ >= 0) close(fd_);
}

absl::Status PagedWriter::IoError(const char* what, uint64_t physical_offset) const {
  return absl::InternalError(absl::StrCat(path_, ": ", what, " at byte offset ", physical_offset,
                                          " failed: ", std::strerror(errno)));
}

absl::Status PagedWriter::Append(absl::Span<const char> data) {
  buffer_.insert(buffer_.end(), data.begin(), data.end());
  logical_size_ += data.size();
  if (buffer_.size() >= kWriteBatchPages * kPagePayload) return FlushFullPages();
  return absl::OkStatus();
}

absl::Status PagedWriter::AppendZeros(size_t count) {
  buffer_.resize(buffer_.size() + count, 0);
  logical_size_ += count;
  if (buffer_.size() >= kWriteBatchPages * kPagePayload) return FlushFullPages();
  return absl::OkStatus();
}

absl::Status PagedWriter::FlushFullPages() {
  const size_t full = buffer_.size() / kPagePayload;
  if (full == 0) return absl::OkStatus();
  if (absl::Status s =
          WritePages(buffer_page_, absl::MakeConstSpan(buffer_).first(full * kPagePayload));
      !s.ok()) {
    return s;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + full * kPagePayload);
  buffer_page_ += full;
  return absl::OkStatus();
}

absl::Status PagedWriter::WritePages(uint64_t first_page, absl::Span<const char> payload) {
  const size_t count = payload.size() / kPagePayload;
  out_.resize(count * kPageSize);
  for (size_t i = 0; i < count; ++i) {
    char* page = out_.data() + i * kPageSize;
    std::memcpy(page, payload.data() + i * kPagePayload, kPagePayload);
    StoreBig32(page + kPagePayload, Crc32c(absl::MakeConstSpan(page, kPagePayload)));
  }
  size_t done = 0;
  while (done < out_.size()) {
    const uint64_t at = first_page * kPageSize + done;
    const ssize_t n = pwrite(fd_, out_.data() + done, out_.size() - done, static_cast<off_t>(at));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return IoError("write", at);
    done += static_cast<size_t>(n);
  }
  return absl::OkStatus();
}

absl::Status PagedWriter::PatchWrittenPage(uint64_t page, uint64_t at,
                                           absl::Span<const char> data) {
  std::array<char, kPageSize> bytes;
  const uint64_t offset = page * kPageSize;
  if (pread(fd_, bytes.data(), kPageSize, static_cast<off_t>(offset)) !=
      static_cast<ssize_t>(kPageSize)) {
    return IoError("re-read", offset);
  }
  std::memcpy(bytes.data() + at, data.data(), data.size());
  StoreBig32(bytes.data() + kPagePayload, Crc32c(absl::MakeConstSpan(bytes.data(), kPagePayload)));
  if (pwrite(fd_, bytes.data(), kPageSize, static_cast<off_t>(offset)) !=
      static_cast<ssize_t>(kPageSize)) {
    return IoError("rewrite", offset);
  }
  return absl::OkStatus();
}

absl::Status PagedWriter::Patch(uint64_t logical_offset, absl::Span<const char> data) {
  if (logical_offset > logical_size_ || data.size() > logical_size_ - logical_offset) {
    return absl::InternalError(absl::StrCat(path_, ": patch of ", data.size(),
                                            " bytes at logical offset ", logical_offset,
                                            " beyond the ", logical_size_, " written"));
  }
  while (!data.empty()) {
    const uint64_t page = logical_offset / kPagePayload;
    const uint64_t at = logical_offset % kPagePayload;
    const size_t take = std::min<size_t>(data.size(), kPagePayload - at);
    if (page >= buffer_page_) {
      std::memcpy(buffer_.data() + (logical_offset - buffer_page_ * kPagePayload), data.data(),
                  take);
    } else if (absl::Status s = PatchWrittenPage(page, at, data.first(take)); !s.ok()) {
      return s;
    }
    logical_offset += take;
    data.remove_prefix(take);
  }
  return absl::OkStatus();
}

uint64_t PagedWriter::physical_size_when_closed() const {
  const uint64_t pages = std::max<uint64_t>(1, (logical_size_ + kPagePayload - 1) / kPagePayload);
  return pages * kPageSize;
}

absl::Status PagedWriter::Close() {
  const uint64_t padded = physical_size_when_closed() / kPageSize * kPagePayload;
  if (absl::Status s = AppendZeros(padded - logical_size_); !s.ok()) return s;
  if (absl::Status s = FlushFullPages(); !s.ok()) return s;
  if (fsync(fd_) != 0) return IoError("fsync", 0);
  const int fd = fd_;
  fd_ = -1;
  if (close(fd) != 0) return IoError("close", 0);
  return absl::OkStatus();
}

}  // namespace scanforge::e57
