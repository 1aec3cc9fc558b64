#include "common/formats/ply/ply_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/formats/ply/ply_header.h"

namespace scanforge {
namespace {

using ply::Type;

// Vertices a block reserves room for at most, bytes of binary vertices per stream read, and the
// largest skip done by reading rather than seeking.
constexpr uint64_t kReserveItems = 1 << 14;
constexpr uint64_t kChunkBytes = 1 << 20;
constexpr uint64_t kScratchBytes = 64 << 10;

// The vertex properties the reader keeps, as indices into a vertex's values.
enum Column { kX, kY, kZ, kIntensity, kRed, kGreen, kBlue, kClassification, kColumns };

template <typename T>
T LoadRaw(const char* p, bool swap) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

double LoadValue(const char* p, Type type, bool swap) {
  switch (type) {
    case Type::kInt8:
      return static_cast<int8_t>(*p);
    case Type::kUint8:
      return static_cast<uint8_t>(*p);
    case Type::kInt16:
      return LoadRaw<int16_t>(p, swap);
    case Type::kUint16:
      return LoadRaw<uint16_t>(p, swap);
    case Type::kInt32:
      return LoadRaw<int32_t>(p, swap);
    case Type::kUint32:
      return LoadRaw<uint32_t>(p, swap);
    case Type::kFloat32:
      return LoadRaw<float>(p, swap);
    case Type::kFloat64:
      return LoadRaw<double>(p, swap);
  }
  return 0;
}

bool IsFloat(Type type) { return type == Type::kFloat32 || type == Type::kFloat64; }

// Clamps, mapping NaN to the low end.
double Clamp(double v, double low, double high) { return v >= low ? std::min(v, high) : low; }

float ToIntensity(double v, Type type) {
  static constexpr double kMax[] = {127, 255, 32767, 65535, 2147483647, 4294967295};
  if (IsFloat(type)) return static_cast<float>(Clamp(v, 0, 1));
  return static_cast<float>(Clamp(v / kMax[static_cast<int>(type)], 0, 1));
}

uint8_t ToColor(double v, Type type) {
  switch (type) {
    case Type::kInt16:
    case Type::kUint16:
      return static_cast<uint8_t>(static_cast<uint32_t>(Clamp(v, 0, 65535)) >> 8);
    case Type::kFloat32:
    case Type::kFloat64:
      return static_cast<uint8_t>(std::lround(Clamp(v, 0, 1) * 255));
    default:
      return static_cast<uint8_t>(Clamp(v, 0, 255));
  }
}

std::string FileStem(const std::string& name) {
  const size_t slash = name.find_last_of('/');
  std::string stem = slash == std::string::npos ? name : name.substr(slash + 1);
  const size_t dot = stem.find_last_of('.');
  if (dot != std::string::npos && dot > 0) stem.resize(dot);
  return stem;
}

// Splits an ascii item on spaces and tabs.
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

// Parsed as a float, a float property's text reads back to what its binary form holds.
bool ParseNumber(absl::string_view word, Type type, double* value) {
  const char* const last = word.data() + word.size();
  if (type == Type::kFloat32) {
    float narrow;
    const auto [end, error] = std::from_chars(word.data(), last, narrow);
    *value = narrow;
    return error == std::errc() && end == last;
  }
  const auto [end, error] = std::from_chars(word.data(), last, *value);
  return error == std::errc() && end == last;
}

class PlyReader : public PointReader {
 public:
  PlyReader(std::unique_ptr<ByteSource> source, ply::Header header, size_t vertex)
      : source_(std::move(source)),
        header_(std::move(header)),
        vertex_(vertex),
        stream_(source_.get()),
        swap_((header_.encoding == ply::Encoding::kBinaryBigEndian) !=
              (std::endian::native == std::endian::big)) {
    const ply::Element& element = header_.elements[vertex_];
    size_t offset = 0;
    for (const ply::Property& property : element.properties) {
      const int column = ColumnOf(property.name);
      columns_.push_back(column);
      if (column >= 0 && !property.count_type.has_value()) {
        present_[column] = true;
        types_[column] = property.type;
        offsets_[column] = offset;
      }
      if (!property.count_type.has_value()) offset += ply::SizeOf(property.type);
    }
    fields_ = 0;
    if (present_[kIntensity]) fields_ |= kFieldIntensity;
    if (present_[kRed] && present_[kGreen] && present_[kBlue]) fields_ |= kFieldColor;
    if (present_[kClassification]) fields_ |= kFieldClassification;
    fixed_size_ = element.FixedSize();
  }

  static bool HasCoordinates(const ply::Element& element) {
    int found = 0;
    for (const ply::Property& property : element.properties) {
      const int column = ColumnOf(property.name);
      if (column >= kX && column <= kZ && !property.count_type.has_value()) found |= 1 << column;
    }
    return found == 7;
  }

  absl::StatusOr<std::optional<ScanInfo>> NextScan() override {
    if (state_ != State::kBeforeScan) {
      state_ = State::kDone;
      return std::nullopt;
    }
    state_ = State::kPositioning;
    ScanInfo scan;
    scan.name = FileStem(source_->name());
    scan.point_count = header_.elements[vertex_].count;
    scan.fields = fields_;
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
    const uint64_t count = header_.elements[vertex_].count;
    block->Reserve(
        static_cast<size_t>(std::min<uint64_t>({max_points, count - next_, kReserveItems})));
    while (block->size() < max_points && next_ < count) {
      absl::Status status;
      if (header_.encoding == ply::Encoding::kAscii) {
        status = ReadAscii(block);
      } else if (fixed_size_.has_value()) {
        status = ReadFixed(max_points - block->size(), block);
      } else {
        status = ReadVariable(block);
      }
      if (!status.ok()) return status;
    }
    if (next_ == count) state_ = State::kDone;
    return block->size();
  }

 private:
  enum class State { kBeforeScan, kPositioning, kInScan, kDone };

  static int ColumnOf(absl::string_view name) {
    if (name == "x") return kX;
    if (name == "y") return kY;
    if (name == "z") return kZ;
    if (name == "intensity" || name == "scalar_intensity") return kIntensity;
    if (name == "red") return kRed;
    if (name == "green") return kGreen;
    if (name == "blue") return kBlue;
    if (name == "classification") return kClassification;
    return -1;
  }

  bool binary() const { return header_.encoding != ply::Encoding::kAscii; }

  absl::Status OffsetError(uint64_t offset, absl::string_view message) const {
    return absl::InvalidArgumentError(
        absl::StrCat(source_->name(), ": offset ", offset, ": ", message));
  }
  absl::Status LineError(absl::string_view message) const {
    return absl::InvalidArgumentError(
        absl::StrCat(source_->name(), ": line ", line_, ": ", message));
  }

  uint64_t Remaining() const {
    return source_->size() > stream_.offset() ? source_->size() - stream_.offset() : 0;
  }

  // Moves past the elements before the vertices and checks that fixed-size binary vertices
  // fit in the input, so that a lying count fails before any point is read.
  absl::Status Position() {
    stream_.Seek(header_.data_offset);
    line_ = header_.data_line;
    for (size_t e = 0; e < vertex_; ++e) {
      if (absl::Status s = SkipElement(header_.elements[e]); !s.ok()) return s;
    }
    const ply::Element& vertex = header_.elements[vertex_];
    if (binary() && fixed_size_.has_value() && *fixed_size_ > 0 &&
        vertex.count > Remaining() / *fixed_size_) {
      return absl::DataLossError(
          absl::StrCat(source_->name(), ": offset ", stream_.offset(), ": element vertex (line ",
                       vertex.line, "): ", vertex.count, " items of ", *fixed_size_,
                       " bytes do not fit in the input's ", source_->size(), " bytes"));
    }
    return absl::OkStatus();
  }

  absl::Status Skip(uint64_t bytes) {
    if (bytes > Remaining()) {
      return absl::DataLossError(absl::StrCat(source_->name(), ": offset ", stream_.offset(),
                                              ": the input ends, ", bytes, " more bytes expected"));
    }
    if (bytes > kScratchBytes) {
      stream_.Seek(stream_.offset() + bytes);
      return absl::OkStatus();
    }
    scratch_.resize(kScratchBytes);
    return stream_.Read(absl::MakeSpan(scratch_.data(), static_cast<size_t>(bytes)));
  }

  absl::Status SkipElement(const ply::Element& element) {
    if (!binary()) {
      for (uint64_t i = 0; i < element.count; ++i) {
        absl::string_view line;
        absl::StatusOr<bool> more = stream_.ReadLine(&line);
        if (!more.ok()) return LineError(more.status().message());
        if (!*more) {
          return LineError(absl::StrCat("the input ends in element ", element.name, " (item ", i,
                                        " of ", element.count, ")"));
        }
        ++line_;
      }
      return absl::OkStatus();
    }
    if (const std::optional<uint64_t> size = element.FixedSize(); size.has_value()) {
      if (*size > 0 && element.count > Remaining() / *size) {
        return absl::DataLossError(absl::StrCat(source_->name(), ": offset ", stream_.offset(),
                                                ": element ", element.name, " (line ", element.line,
                                                "): ", element.count, " items of ", *size,
                                                " bytes do not fit in the input"));
      }
      return Skip(element.count * *size);
    }
    for (uint64_t i = 0; i < element.count; ++i) {
      for (const ply::Property& property : element.properties) {
        if (!property.count_type.has_value()) {
          if (absl::Status s = Skip(ply::SizeOf(property.type)); !s.ok()) return s;
          continue;
        }
        if (absl::Status s = SkipList(property); !s.ok()) return s;
      }
    }
    return absl::OkStatus();
  }

  // A binary list: its count, then that many items.
  absl::Status SkipList(const ply::Property& property) {
    const uint64_t at = stream_.offset();
    char bytes[8];
    if (absl::Status s = stream_.Read(absl::MakeSpan(bytes, ply::SizeOf(*property.count_type)));
        !s.ok()) {
      return s;
    }
    const double count = LoadValue(bytes, *property.count_type, swap_);
    const uint64_t size = ply::SizeOf(property.type);
    if (count < 0) {
      return OffsetError(at, absl::StrCat("list ", property.name, " has a count of ", count));
    }
    if (static_cast<uint64_t>(count) > Remaining() / size) {
      return absl::DataLossError(absl::StrCat(source_->name(), ": offset ", at, ": list ",
                                              property.name, " of ", static_cast<uint64_t>(count),
                                              " items runs past the end of the input"));
    }
    return Skip(static_cast<uint64_t>(count) * size);
  }

  void Append(const double* values, PointBlock* block) const {
    if (!std::isfinite(values[kX]) || !std::isfinite(values[kY]) || !std::isfinite(values[kZ])) {
      return;
    }
    block->x.push_back(values[kX]);
    block->y.push_back(values[kY]);
    block->z.push_back(values[kZ]);
    if (fields_ & kFieldIntensity) {
      block->intensity.push_back(ToIntensity(values[kIntensity], types_[kIntensity]));
    }
    if (fields_ & kFieldColor) {
      block->red.push_back(ToColor(values[kRed], types_[kRed]));
      block->green.push_back(ToColor(values[kGreen], types_[kGreen]));
      block->blue.push_back(ToColor(values[kBlue], types_[kBlue]));
    }
    if (fields_ & kFieldClassification) {
      block->classification.push_back(
          static_cast<uint8_t>(std::lround(Clamp(values[kClassification], 0, 255))));
    }
  }

  absl::Status ReadFixed(size_t want, PointBlock* block) {
    const size_t size = static_cast<size_t>(*fixed_size_);
    const size_t items =
        static_cast<size_t>(std::min<uint64_t>({want, header_.elements[vertex_].count - next_,
                                                std::max<uint64_t>(1, kChunkBytes / size)}));
    chunk_.resize(items * size);
    if (absl::Status s = stream_.Read(absl::MakeSpan(chunk_)); !s.ok()) return s;
    double values[kColumns] = {};
    for (size_t i = 0; i < items; ++i) {
      const char* item = chunk_.data() + i * size;
      for (int c = 0; c < kColumns; ++c) {
        if (present_[c]) values[c] = LoadValue(item + offsets_[c], types_[c], swap_);
      }
      Append(values, block);
    }
    next_ += items;
    return absl::OkStatus();
  }

  absl::Status ReadVariable(PointBlock* block) {
    double values[kColumns] = {};
    const ply::Element& element = header_.elements[vertex_];
    for (size_t p = 0; p < element.properties.size(); ++p) {
      const ply::Property& property = element.properties[p];
      if (property.count_type.has_value()) {
        if (absl::Status s = SkipList(property); !s.ok()) return s;
        continue;
      }
      char bytes[8];
      if (absl::Status s = stream_.Read(absl::MakeSpan(bytes, ply::SizeOf(property.type)));
          !s.ok()) {
        return s;
      }
      if (columns_[p] >= 0) values[columns_[p]] = LoadValue(bytes, property.type, swap_);
    }
    Append(values, block);
    ++next_;
    return absl::OkStatus();
  }

  absl::Status ReadAscii(PointBlock* block) {
    absl::string_view line;
    absl::StatusOr<bool> more = stream_.ReadLine(&line);
    if (!more.ok()) return LineError(more.status().message());
    if (!*more) {
      return LineError(absl::StrCat("the input ends at vertex ", next_, " of ",
                                    header_.elements[vertex_].count));
    }
    SplitWords(line, &words_);
    double values[kColumns] = {};
    const ply::Element& element = header_.elements[vertex_];
    size_t w = 0;
    for (size_t p = 0; p < element.properties.size(); ++p) {
      const ply::Property& property = element.properties[p];
      if (w >= words_.size()) {
        return LineError(absl::StrCat("vertex ", next_, " ends before property ", property.name));
      }
      double value;
      if (!ParseNumber(words_[w], property.count_type.value_or(property.type), &value)) {
        return LineError(absl::StrCat("vertex ", next_, " property ", property.name, ": \"",
                                      words_[w], "\" is not a number"));
      }
      ++w;
      if (property.count_type.has_value()) {
        if (!(value >= 0) || value > static_cast<double>(words_.size() - w)) {
          return LineError(absl::StrCat("vertex ", next_, " list ", property.name, " has ", value,
                                        " items, the line fewer"));
        }
        w += static_cast<size_t>(value);
      } else if (columns_[p] >= 0) {
        values[columns_[p]] = value;
      }
    }
    if (w != words_.size()) {
      return LineError(
          absl::StrCat("vertex ", next_, " has ", words_.size(), " values, its properties ", w));
    }
    Append(values, block);
    ++next_;
    ++line_;
    return absl::OkStatus();
  }

  std::unique_ptr<ByteSource> source_;
  const ply::Header header_;
  const size_t vertex_;  // index of the vertex element
  ByteStream stream_;
  const bool swap_;
  std::vector<int> columns_;  // per vertex property: its Column, or -1
  std::array<bool, kColumns> present_{};
  std::array<Type, kColumns> types_{};
  std::array<size_t, kColumns> offsets_{};  // in a fixed-size binary vertex
  std::optional<uint64_t> fixed_size_;
  uint32_t fields_ = 0;
  State state_ = State::kBeforeScan;
  uint64_t next_ = 0;  // vertices consumed
  int64_t line_ = 0;   // of the next ascii line
  std::vector<char> chunk_;
  std::vector<char> scratch_;
  std::vector<absl::string_view> words_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<PointReader>> OpenPlyReader(std::unique_ptr<ByteSource> source) {
  absl::StatusOr<ply::Header> header = ply::ReadHeader(*source);
  if (!header.ok()) return header.status();
  for (size_t e = 0; e < header->elements.size(); ++e) {
    const ply::Element& element = header->elements[e];
    if (element.name != "vertex") continue;
    if (!PlyReader::HasCoordinates(element)) {
      return absl::InvalidArgumentError(
          absl::StrCat(source->name(), ": line ", element.line,
                       ": element vertex lacks one of the scalar properties x, y and z"));
    }
    return std::make_unique<PlyReader>(std::move(source), *std::move(header), e);
  }
  return absl::InvalidArgumentError(
      absl::StrCat(source->name(), ": line 1: the header declares no element vertex"));
}

}  // namespace scanforge
