#include "common/formats/las/las_reader.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/formats/las/las_header.h"

namespace scanforge {
namespace {

// Bytes of records per ReadAt: enough to amortise the call, little enough to keep memory
// bounded whatever Read's max_points and the record length.
constexpr uint64_t kChunkBytes = 2 << 20;

template <typename T>
T Load(const char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

std::string FileStem(const std::string& name) {
  const size_t slash = name.find_last_of('/');
  std::string stem = slash == std::string::npos ? name : name.substr(slash + 1);
  const size_t dot = stem.find_last_of('.');
  if (dot != std::string::npos && dot > 0) stem.resize(dot);
  return stem;
}

class LasReader : public PointReader {
 public:
  LasReader(std::unique_ptr<ByteSource> source, const las::Header& header,
            const las::PointLayout& layout)
      : source_(std::move(source)),
        header_(header),
        layout_(layout),
        chunk_records_(std::max<uint64_t>(1, kChunkBytes / header.record_length)) {
    fields_ = kFieldIntensity | kFieldClassification;
    if (layout_.rgb_offset >= 0) fields_ |= kFieldColor;
  }

  absl::StatusOr<std::optional<ScanInfo>> NextScan() override {
    if (state_ != State::kBeforeScan) {
      state_ = State::kDone;
      return std::nullopt;
    }
    if (layout_.rgb_offset >= 0) {
      absl::StatusOr<bool> eight_bit = ColorsAreEightBit();
      if (!eight_bit.ok()) return eight_bit.status();
      eight_bit_color_ = *eight_bit;
    }
    state_ = State::kInScan;
    ScanInfo scan;
    scan.name = FileStem(source_->name());
    scan.point_count = header_.point_count;
    scan.fields = fields_;
    return scan;
  }

  absl::StatusOr<size_t> Read(size_t max_points, PointBlock* block) override {
    if (state_ == State::kBeforeScan) {
      return absl::FailedPreconditionError(
          absl::StrCat(source_->name(), ": Read called before NextScan"));
    }
    block->Reset(fields_);
    if (state_ == State::kDone) return 0;
    const size_t n =
        static_cast<size_t>(std::min<uint64_t>(max_points, header_.point_count - next_record_));
    Resize(n, block);
    for (size_t done = 0; done < n;) {
      const size_t chunk = static_cast<size_t>(std::min<uint64_t>(n - done, chunk_records_));
      absl::StatusOr<const char*> records = LoadRecords(next_record_, chunk);
      if (!records.ok()) return records.status();
      Decode(*records, chunk, done, block);
      done += chunk;
      next_record_ += chunk;
    }
    return n;
  }

 private:
  enum class State { kBeforeScan, kInScan, kDone };

  // Records [first, first + count) into buffer_; the header check guaranteed that they lie
  // inside the file, so an error here means the file changed or could not be read.
  absl::StatusOr<const char*> LoadRecords(uint64_t first, size_t count) {
    const size_t bytes = count * header_.record_length;
    if (buffer_.size() < bytes) buffer_.resize(bytes);
    const uint64_t at = header_.point_offset + first * header_.record_length;
    if (absl::Status s = source_->ReadAt(at, absl::MakeSpan(buffer_.data(), bytes)); !s.ok()) {
      return absl::DataLossError(absl::StrCat(source_->name(), ": offset ", at, " (point record ",
                                              first, "): cannot read ", count,
                                              " records: ", s.message()));
    }
    return buffer_.data();
  }

  absl::StatusOr<bool> ColorsAreEightBit() {
    for (uint64_t first = 0; first < header_.point_count; first += chunk_records_) {
      const size_t chunk =
          static_cast<size_t>(std::min<uint64_t>(header_.point_count - first, chunk_records_));
      absl::StatusOr<const char*> records = LoadRecords(first, chunk);
      if (!records.ok()) return records.status();
      for (size_t i = 0; i < chunk; ++i) {
        const char* rgb = *records + i * header_.record_length + layout_.rgb_offset;
        if ((Load<uint16_t>(rgb) | Load<uint16_t>(rgb + 2) | Load<uint16_t>(rgb + 4)) > 255) {
          return false;
        }
      }
    }
    return true;
  }

  void Resize(size_t n, PointBlock* block) const {
    block->x.resize(n);
    block->y.resize(n);
    block->z.resize(n);
    block->intensity.resize(n);
    block->classification.resize(n);
    if (block->has(kFieldColor)) {
      block->red.resize(n);
      block->green.resize(n);
      block->blue.resize(n);
    }
  }

  void Decode(const char* records, size_t count, size_t at, PointBlock* block) const {
    const double sx = header_.scale[0], sy = header_.scale[1], sz = header_.scale[2];
    const double ox = header_.offset[0], oy = header_.offset[1], oz = header_.offset[2];
    const size_t length = header_.record_length;
    const int class_at = layout_.extended ? 16 : 15;
    const uint8_t class_mask = layout_.extended ? 0xff : 0x1f;
    for (size_t i = 0; i < count; ++i) {
      const char* p = records + i * length;
      block->x[at + i] = Load<int32_t>(p) * sx + ox;
      block->y[at + i] = Load<int32_t>(p + 4) * sy + oy;
      block->z[at + i] = Load<int32_t>(p + 8) * sz + oz;
      block->intensity[at + i] = static_cast<float>(Load<uint16_t>(p + 12)) / 65535.0f;
      block->classification[at + i] = static_cast<uint8_t>(p[class_at]) & class_mask;
    }
    if (layout_.rgb_offset < 0) return;
    const int shift = eight_bit_color_ ? 0 : 8;
    for (size_t i = 0; i < count; ++i) {
      const char* rgb = records + i * length + layout_.rgb_offset;
      block->red[at + i] = static_cast<uint8_t>(Load<uint16_t>(rgb) >> shift);
      block->green[at + i] = static_cast<uint8_t>(Load<uint16_t>(rgb + 2) >> shift);
      block->blue[at + i] = static_cast<uint8_t>(Load<uint16_t>(rgb + 4) >> shift);
    }
  }

  std::unique_ptr<ByteSource> source_;
  const las::Header header_;
  const las::PointLayout layout_;
  const uint64_t chunk_records_;
  uint32_t fields_ = 0;
  State state_ = State::kBeforeScan;
  bool eight_bit_color_ = false;
  uint64_t next_record_ = 0;
  std::vector<char> buffer_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<PointReader>> OpenLasReader(std::unique_ptr<ByteSource> source) {
  absl::StatusOr<las::Header> header = las::ReadHeader(*source);
  if (!header.ok()) return header.status();
  const std::optional<las::PointLayout> layout = las::LayoutOfFormat(header->point_format);
  return std::make_unique<LasReader>(std::move(source), *header, *layout);
}

}  // namespace scanforge
