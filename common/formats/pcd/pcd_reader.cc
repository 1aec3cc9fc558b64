#include "common/formats/pcd/pcd_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/formats/pcd/lzf.h"
#include "common/formats/pcd/pcd_header.h"

namespace scanforge {
namespace {

static_assert(std::endian::native == std::endian::little,
              "PCD binary data is written in the writer's byte order, little-endian in practice");

// Points a block reserves room for at most, and bytes of binary points per ReadAt: bounded
// memory whatever Read's max_points and the record size.
constexpr uint64_t kReservePoints = 1 << 14;
constexpr uint64_t kChunkBytes = 1 << 20;

// The fields the reader keeps.
enum Column { kX, kY, kZ, kIntensity, kRgb, kClassification, kColumns };

int ColumnOf(absl::string_view name) {
  if (name == "x") return kX;
  if (name == "y") return kY;
  if (name == "z") return kZ;
  if (name == "intensity") return kIntensity;
  if (name == "rgb" || name == "rgba") return kRgb;
  if (name == "classification") return kClassification;
  return -1;
}

template <typename T>
T Load(const char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

double LoadValue(const char* p, char type, int size) {
  if (type == 'F') return size == 4 ? Load<float>(p) : Load<double>(p);
  if (type == 'I') {
    switch (size) {
      case 1:
        return Load<int8_t>(p);
      case 2:
        return Load<int16_t>(p);
      case 4:
        return Load<int32_t>(p);
      default:
        return static_cast<double>(Load<int64_t>(p));
    }
  }
  switch (size) {
    case 1:
      return Load<uint8_t>(p);
    case 2:
      return Load<uint16_t>(p);
    case 4:
      return Load<uint32_t>(p);
    default:
      return static_cast<double>(Load<uint64_t>(p));
  }
}

// Clamps, mapping NaN to the low end.
double Clamp(double v, double low, double high) { return v >= low ? std::min(v, high) : low; }

std::string FileStem(const std::string& name) {
  const size_t slash = name.find_last_of('/');
  std::string stem = slash == std::string::npos ? name : name.substr(slash + 1);
  const size_t dot = stem.find_last_of('.');
  if (dot != std::string::npos && dot > 0) stem.resize(dot);
  return stem;
}

void SplitWords(absl::string_view line, std::vector<absl::string_view>* words) {
  words->clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words->push_back(line.substr(start, i - start));
  }
}

template <typename T>
bool Parse(absl::string_view word, T* value) {
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), *value);
  return error == std::errc() && end == word.data() + word.size();
}

// Where a kept field lies: its type, and its value's offset in a binary record and index among
// an ascii line's values.
struct Slot {
  bool present = false;
  char type = 'F';
  int size = 4;
  uint64_t offset = 0;
  size_t word = 0;
  size_t field = 0;  // index in the header
};

class PcdReader : public PointReader {
 public:
  PcdReader(std::unique_ptr<ByteSource> source, pcd::Header header)
      : source_(std::move(source)), header_(std::move(header)), stream_(source_.get()) {
    size_t word = 0;
    for (size_t f = 0; f < header_.fields.size(); ++f) {
      const pcd::Field& field = header_.fields[f];
      const int column = ColumnOf(field.name);
      if (column >= 0 && field.count == 1 && !slots_[column].present &&
          (column != kRgb || field.size == 4)) {
        slots_[column] = {true, field.type, field.size, field.offset, word, f};
      }
      word += field.count;
    }
    const Slot& intensity = slots_[kIntensity];
    if (intensity.present && intensity.type != 'F') {
      intensity_scale_ = std::ldexp(1.0, 8 * intensity.size - (intensity.type == 'I' ? 1 : 0)) - 1;
    }
    words_per_point_ = word;
    if (slots_[kIntensity].present) fields_ |= kFieldIntensity;
    if (slots_[kRgb].present) fields_ |= kFieldColor;
    if (slots_[kClassification].present) fields_ |= kFieldClassification;
    if (header_.height > 1) fields_ |= kFieldRowColumn;
  }

  absl::StatusOr<std::optional<ScanInfo>> NextScan() override {
    if (state_ != State::kBeforeScan) {
      state_ = State::kDone;
      return std::nullopt;
    }
    state_ = State::kPositioning;
    ScanInfo scan;
    scan.name = FileStem(source_->name());
    scan.point_count = header_.points;
    scan.fields = fields_;
    if (header_.height > 1) {
      scan.rows = static_cast<int64_t>(header_.height);
      scan.columns = static_cast<int64_t>(header_.width);
    }
    return scan;
  }

  absl::StatusOr<size_t> Read(size_t max_points, PointBlock* block) override {
    if (state_ == State::kBeforeScan) {
      return absl::FailedPreconditionError(
          absl::StrCat(source_->name(), ": Read called before NextScan"));
    }
    block->Reset(fields_);
    if (state_ == State::kPositioning) {
      if (absl::Status s = Position(); !s.ok()) return s;
      state_ = State::kInScan;
    }
    if (state_ == State::kDone) return 0;
    block->Reserve(static_cast<size_t>(
        std::min<uint64_t>({max_points, header_.points - next_, kReservePoints})));
    while (block->size() < max_points && next_ < header_.points) {
      if (header_.data == pcd::Data::kAscii) {
        if (absl::Status s = ReadAscii(block); !s.ok()) return s;
      } else if (header_.data == pcd::Data::kBinary) {
        if (absl::Status s = ReadBinary(max_points - block->size(), block); !s.ok()) return s;
      } else {
        ReadDecompressed(max_points - block->size(), block);
      }
    }
    if (next_ == header_.points) state_ = State::kDone;
    return block->size();
  }

 private:
  enum class State { kBeforeScan, kPositioning, kInScan, kDone };

  absl::Status DataError(uint64_t offset, absl::string_view message) const {
    return absl::DataLossError(absl::StrCat(source_->name(), ": offset ", offset, ": ", message));
  }
  absl::Status LineError(absl::string_view message) const {
    return absl::InvalidArgumentError(
        absl::StrCat(source_->name(), ": line ", line_, ": ", message));
  }

  absl::Status Position() {
    const uint64_t available = source_->size() - header_.data_offset;
    switch (header_.data) {
      case pcd::Data::kAscii:
        stream_.Seek(header_.data_offset);
        line_ = header_.data_line;
        return absl::OkStatus();
      case pcd::Data::kBinary:
        if (header_.points > available / header_.record_size) {
          return DataError(
              header_.data_offset,
              absl::StrCat(header_.points, " points of ", header_.record_size,
                           " bytes do not fit in the input's ", source_->size(), " bytes"));
        }
        return absl::OkStatus();
      case pcd::Data::kBinaryCompressed:
        return Decompress(available);
    }
    return absl::OkStatus();
  }

  // binary_compressed: two 32-bit sizes, then LZF data that expands to every field's values
  // in turn, all points of the first field, then of the second, ...
  absl::Status Decompress(uint64_t available) {
    if (header_.points == 0) return absl::OkStatus();
    const uint64_t at = header_.data_offset;
    char sizes[8];
    if (available < sizeof(sizes)) {
      return DataError(at, "the input ends before the compressed sizes");
    }
    if (absl::Status s = source_->ReadAt(at, absl::MakeSpan(sizes)); !s.ok()) return s;
    const uint64_t compressed = Load<uint32_t>(sizes);
    const uint64_t uncompressed = Load<uint32_t>(sizes + 4);
    if (header_.points > std::numeric_limits<uint32_t>::max() / header_.record_size ||
        uncompressed != header_.points * header_.record_size) {
      return DataError(
          at + 4, absl::StrCat("uncompressed size ", uncompressed, " is not POINTS ",
                               header_.points, " * ", header_.record_size, " bytes per point"));
    }
    if (compressed > available - sizeof(sizes)) {
      return DataError(
          at, absl::StrCat("compressed size ", compressed, " runs past the end of the input"));
    }
    if (uncompressed > compressed * pcd::kLzfMaxExpansion) {
      return DataError(at, absl::StrCat(compressed, " LZF bytes cannot expand to ", uncompressed));
    }
    std::string input(compressed, '\0');
    if (absl::Status s = source_->ReadAt(at + sizeof(sizes), absl::MakeSpan(input)); !s.ok()) {
      return s;
    }
    decompressed_.resize(uncompressed);
    if (absl::Status s = pcd::LzfDecompress(input, absl::MakeSpan(decompressed_)); !s.ok()) {
      return DataError(at + sizeof(sizes), absl::StrCat("binary_compressed data: ", s.message()));
    }
    return absl::OkStatus();
  }

  // Appends point `index` unless a coordinate is not finite.
  void Append(const double* values, uint32_t rgb, uint64_t index, PointBlock* block) const {
    if (!std::isfinite(values[kX]) || !std::isfinite(values[kY]) || !std::isfinite(values[kZ])) {
      return;
    }
    block->x.push_back(values[kX]);
    block->y.push_back(values[kY]);
    block->z.push_back(values[kZ]);
    if (fields_ & kFieldIntensity) {
      block->intensity.push_back(
          static_cast<float>(Clamp(values[kIntensity] / intensity_scale_, 0, 1)));
    }
    if (fields_ & kFieldColor) {
      block->red.push_back(static_cast<uint8_t>(rgb >> 16));
      block->green.push_back(static_cast<uint8_t>(rgb >> 8));
      block->blue.push_back(static_cast<uint8_t>(rgb));
    }
    if (fields_ & kFieldClassification) {
      block->classification.push_back(
          static_cast<uint8_t>(std::lround(Clamp(values[kClassification], 0, 255))));
    }
    if (fields_ & kFieldRowColumn) {
      block->row.push_back(static_cast<int32_t>(index / header_.width));
      block->column.push_back(static_cast<int32_t>(index % header_.width));
    }
  }

  // Point `index` from its fields' values at `base[column] + index * stride[column]`.
  void Decode(const std::array<const char*, kColumns>& base,
              const std::array<uint64_t, kColumns>& stride, uint64_t index, uint64_t point,
              PointBlock* block) const {
    double values[kColumns] = {};
    uint32_t rgb = 0;
    for (int c = 0; c < kColumns; ++c) {
      if (!slots_[c].present) continue;
      const char* p = base[c] + index * stride[c];
      if (c == kRgb) {
        rgb = Load<uint32_t>(p);
      } else {
        values[c] = LoadValue(p, slots_[c].type, slots_[c].size);
      }
    }
    Append(values, rgb, point, block);
  }

  absl::Status ReadBinary(size_t want, PointBlock* block) {
    const uint64_t count = std::min<uint64_t>(
        {want, header_.points - next_, std::max<uint64_t>(1, kChunkBytes / header_.record_size)});
    const uint64_t at = header_.data_offset + next_ * header_.record_size;
    chunk_.resize(count * header_.record_size);
    if (absl::Status s = source_->ReadAt(at, absl::MakeSpan(chunk_)); !s.ok()) return s;
    std::array<const char*, kColumns> base{};
    std::array<uint64_t, kColumns> stride{};
    for (int c = 0; c < kColumns; ++c) {
      base[c] = chunk_.data() + slots_[c].offset;
      stride[c] = header_.record_size;
    }
    for (uint64_t i = 0; i < count; ++i) Decode(base, stride, i, next_ + i, block);
    next_ += count;
    return absl::OkStatus();
  }

  void ReadDecompressed(size_t want, PointBlock* block) {
    const uint64_t count = std::min<uint64_t>(want, header_.points - next_);
    std::array<const char*, kColumns> base{};
    std::array<uint64_t, kColumns> stride{};
    for (int c = 0; c < kColumns; ++c) {
      base[c] = decompressed_.data() + header_.points * slots_[c].offset;
      stride[c] = slots_[c].size;
    }
    for (uint64_t i = 0; i < count; ++i) Decode(base, stride, next_ + i, next_ + i, block);
    next_ += count;
  }

  absl::Status ReadAscii(PointBlock* block) {
    absl::string_view line;
    absl::StatusOr<bool> more = stream_.ReadLine(&line);
    if (!more.ok()) return LineError(more.status().message());
    if (!*more) {
      return LineError(absl::StrCat("the input ends at point ", next_, " of ", header_.points));
    }
    SplitWords(line, &words_);
    if (words_.size() != words_per_point_) {
      return LineError(absl::StrCat("point ", next_, " has ", words_.size(), " values, the fields ",
                                    words_per_point_));
    }
    double values[kColumns] = {};
    uint32_t rgb = 0;
    for (int c = 0; c < kColumns; ++c) {
      const Slot& slot = slots_[c];
      if (!slot.present) continue;
      const absl::string_view word = words_[slot.word];
      bool ok;
      if (c != kRgb && slot.type == 'F' && slot.size == 4) {
        // Parsed as a float, a float field's text reads back to what its binary form holds.
        float value;
        ok = Parse(word, &value);
        values[c] = value;
      } else if (c != kRgb) {
        ok = Parse(word, &values[c]);
      } else if (slot.type != 'F' || word.find_first_not_of("0123456789") == word.npos) {
        // PCL writes packed colour as an integer even where the field is typed F.
        ok = Parse(word, &rgb);
      } else {
        float packed;
        ok = Parse(word, &packed);
        rgb = std::bit_cast<uint32_t>(packed);
      }
      if (!ok) {
        return LineError(absl::StrCat("point ", next_, " field ", header_.fields[slot.field].name,
                                      ": \"", word, "\" is not a number"));
      }
    }
    Append(values, rgb, next_, block);
    ++next_;
    ++line_;
    return absl::OkStatus();
  }

  std::unique_ptr<ByteSource> source_;
  const pcd::Header header_;
  ByteStream stream_;
  std::array<Slot, kColumns> slots_{};
  size_t words_per_point_ = 0;
  double intensity_scale_ = 1;  // integer intensities are divided by their type's maximum
  uint32_t fields_ = 0;
  State state_ = State::kBeforeScan;
  uint64_t next_ = 0;  // points consumed
  int64_t line_ = 0;   // of the next ascii line
  std::vector<char> chunk_;
  std::vector<char> decompressed_;
  std::vector<absl::string_view> words_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<PointReader>> OpenPcdReader(std::unique_ptr<ByteSource> source) {
  absl::StatusOr<pcd::Header> header = pcd::ReadHeader(*source);
  if (!header.ok()) return header.status();
  return std::make_unique<PcdReader>(std::move(source), *std::move(header));
}

}  // namespace scanforge
