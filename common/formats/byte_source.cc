#include "common/formats/byte_source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

class FileSource : public ByteSource {
 public:
  FileSource(std::string path, int fd, uint64_t size)
      : path_(std::move(path)), fd_(fd), size_(size) {}
  ~FileSource() override { close(fd_); }

  const std::string& name() const override { return path_; }
  uint64_t size() const override { return size_; }

  absl::Status ReadAt(uint64_t offset, absl::Span<char> out) override {
    if (offset > size_ || out.size() > size_ - offset) {
      return absl::OutOfRangeError(absl::StrCat(path_, ": offset ", offset, ": need ", out.size(),
                                                " bytes, the file has ", size_));
    }
    size_t done = 0;
    while (done < out.size()) {
      ssize_t n =
          pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        return absl::DataLossError(
            absl::StrCat(path_, ": offset ", offset + done,
                         ": read failed: ", n < 0 ? std::strerror(errno) : "unexpected end"));
      }
      done += static_cast<size_t>(n);
    }
    return absl::OkStatus();
  }

 private:
  std::string path_;
  int fd_;
  uint64_t size_;
};

class StringSource : public ByteSource {
 public:
  StringSource(std::string data, std::string name)
      : data_(std::move(data)), name_(std::move(name)) {}
  const std::string& name() const override { return name_; }
  uint64_t size() const override { return data_.size(); }
  absl::Status ReadAt(uint64_t offset, absl::Span<char> out) override {
    if (offset > data_.size() || out.size() > data_.size() - offset) {
      return absl::OutOfRangeError(absl::StrCat(name_, ": offset ", offset, ": need ", out.size(),
                                                " bytes, the input has ", data_.size()));
    }
    std::memcpy(out.data(), data_.data() + offset, out.size());
    return absl::OkStatus();
  }

 private:
  std::string data_;
  std::string name_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<ByteSource>> OpenFileSource(const std::string& path) {
  int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return absl::NotFoundError(absl::StrCat(path, ": cannot open: ", std::strerror(errno)));
  }
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    return absl::InvalidArgumentError(absl::StrCat(path, ": not a regular file"));
  }
  posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
  return std::make_unique<FileSource>(path, fd, static_cast<uint64_t>(st.st_size));
}

std::unique_ptr<ByteSource> MemorySource(std::string data, std::string name) {
  return std::make_unique<StringSource>(std::move(data), std::move(name));
}

absl::Status ByteStream::Fill() {
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  const uint64_t next = offset_ + end_;
  const uint64_t left = source_->size() > next ? source_->size() - next : 0;
  const size_t take = static_cast<size_t>(std::min<uint64_t>(left, buffer_.size() - end_));
  if (take == 0) return absl::OkStatus();
  if (absl::Status s = source_->ReadAt(next, absl::MakeSpan(buffer_.data() + end_, take));
      !s.ok()) {
    return s;
  }
  end_ += take;
  return absl::OkStatus();
}

absl::Status ByteStream::Read(absl::Span<char> out) {
  size_t done = 0;
  while (done < out.size()) {
    if (begin_ == end_) {
      if (absl::Status s = Fill(); !s.ok()) return s;
      if (begin_ == end_) {
        return absl::OutOfRangeError(absl::StrCat(source_->name(), ": offset ", offset_,
                                                  ": input ends, ", out.size() - done,
                                                  " more bytes expected"));
      }
    }
    const size_t take = std::min(out.size() - done, end_ - begin_);
    std::memcpy(out.data() + done, buffer_.data() + begin_, take);
    begin_ += take;
    offset_ += take;
    done += take;
  }
  return absl::OkStatus();
}

absl::StatusOr<bool> ByteStream::ReadLine(absl::string_view* line) {
  while (true) {
    const char* start = buffer_.data() + begin_;
    const void* newline = std::memchr(start, '\n', end_ - begin_);
    if (newline != nullptr) {
      size_t length = static_cast<const char*>(newline) - start;
      const size_t consumed = length + 1;
      if (length > 0 && start[length - 1] == '\r') --length;
      *line = absl::string_view(start, length);
      begin_ += consumed;
      offset_ += consumed;
      return true;
    }
    const size_t pending = end_ - begin_;
    if (offset_ + pending >= source_->size()) {
      if (pending == 0) return false;
      size_t length = pending;
      if (start[length - 1] == '\r') --length;
      *line = absl::string_view(start, length);
      begin_ = end_;
      offset_ += pending;
      return true;
    }
    if (begin_ == 0 && end_ == buffer_.size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          source_->name(), ": offset ", offset_, ": line longer than ", buffer_.size(), " bytes"));
    }
    if (absl::Status s = Fill(); !s.ok()) return s;
  }
}

void ByteStream::Seek(uint64_t offset) {
  offset_ = offset;
  begin_ = end_ = 0;
}

}  // namespace scanforge
