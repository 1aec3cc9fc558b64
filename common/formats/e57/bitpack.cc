#include "common/formats/e57/bitpack.h"

#include <bit>
#include <cstring>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/formats/e57/byte_order.h"

namespace scanforge::e57 {

int FieldCodec::bits() const {
  switch (encoding) {
    case Encoding::kFloat:
      return 32;
    case Encoding::kDouble:
      return 64;
    case Encoding::kInteger:
    case Encoding::kScaledInteger:
      break;
  }
  // Unsigned arithmetic: the span of [INT64_MIN, INT64_MAX] does not fit a signed integer.
  const uint64_t span = static_cast<uint64_t>(maximum) - static_cast<uint64_t>(minimum);
  return std::bit_width(span);
}

int FieldCodec::word_bytes() const {
  const int b = bits();
  return b <= 8 ? 1 : b <= 16 ? 2 : b <= 32 ? 4 : 8;
}

BitUnpacker::BitUnpacker(const FieldCodec& codec)
    : codec_(codec), bits_(codec.bits()), data_(kPadding, 0) {}

void BitUnpacker::Append(absl::Span<const char> bytes) {
  const size_t consumed = bit_ / 8;
  if (consumed > 0) {
    std::memmove(data_.data(), data_.data() + consumed, size_ - consumed);
    size_ -= consumed;
    bit_ -= consumed * 8;
  }
  data_.resize(size_ + bytes.size() + kPadding);
  std::memcpy(data_.data() + size_, bytes.data(), bytes.size());
  size_ += bytes.size();
  std::memset(data_.data() + size_, 0, kPadding);
}

uint64_t BitUnpacker::available() const {
  if (bits_ == 0) return std::numeric_limits<uint64_t>::max();
  return (size_ * 8 - bit_) / bits_;
}

absl::Status BitUnpacker::Decode(absl::Span<double> out, uint64_t first_record) {
  const uint8_t* d = data_.data();
  switch (codec_.encoding) {
    case Encoding::kFloat:
      for (size_t i = 0; i < out.size(); ++i, bit_ += 32) {
        out[i] = LoadLittle<float>(d + bit_ / 8);
      }
      return absl::OkStatus();
    case Encoding::kDouble:
      for (size_t i = 0; i < out.size(); ++i, bit_ += 64) {
        out[i] = LoadLittle<double>(d + bit_ / 8);
      }
      return absl::OkStatus();
    case Encoding::kInteger:
    case Encoding::kScaledInteger:
      break;
  }
  const uint64_t span =
      static_cast<uint64_t>(codec_.maximum) - static_cast<uint64_t>(codec_.minimum);
  const uint64_t mask = bits_ == 64 ? ~uint64_t{0} : (uint64_t{1} << bits_) - 1;
  const bool scaled = codec_.encoding == Encoding::kScaledInteger;
  uint64_t bit = bit_;
  for (size_t i = 0; i < out.size(); ++i, bit += bits_) {
    const uint64_t shift = bit % 8;
    uint64_t v = LoadLittle<uint64_t>(d + bit / 8) >> shift;
    // Past 56 bits a value can reach into a ninth byte.
    if (bits_ > 56 && shift > 0) v |= uint64_t{d[bit / 8 + 8]} << (64 - shift);
    v &= mask;
    if (v > span) {
      return absl::InvalidArgumentError(absl::StrCat(
          "record ", first_record + i, ": stored value ", static_cast<uint64_t>(codec_.minimum) + v,
          " is above the declared maximum ", codec_.maximum));
    }
    const auto stored = static_cast<int64_t>(static_cast<uint64_t>(codec_.minimum) + v);
    out[i] = scaled ? static_cast<double>(stored) * codec_.scale + codec_.offset
                    : static_cast<double>(stored);
  }
  bit_ = bit;
  return absl::OkStatus();
}

BitPacker::BitPacker(const FieldCodec& codec) : codec_(codec), bits_(codec.bits()) {}

void BitPacker::FlushWord() {
  const size_t at = bytes_.size();
  bytes_.resize(at + 8);
  StoreLittle(bytes_.data() + at, static_cast<uint64_t>(accumulator_));
  accumulator_ >>= 64;
  pending_bits_ -= 64;
}

void BitPacker::PutFloat(double value) {
  const size_t at = bytes_.size();
  if (codec_.encoding == Encoding::kFloat) {
    bytes_.resize(at + 4);
    StoreLittle(bytes_.data() + at, static_cast<float>(value));
  } else {
    bytes_.resize(at + 8);
    StoreLittle(bytes_.data() + at, value);
  }
}

void BitPacker::Finish() {
  if (!codec_.is_integer() || bits_ == 0) return;
  const size_t word = codec_.word_bytes();
  const size_t bytes = (static_cast<size_t>(pending_bits_) + 8 * word - 1) / (8 * word) * word;
  const size_t at = bytes_.size();
  bytes_.resize(at + bytes, 0);
  for (size_t i = 0; i < bytes; ++i) {
    bytes_[at + i] = static_cast<char>(static_cast<uint64_t>(accumulator_ >> (8 * i)) & 0xff);
  }
  accumulator_ = 0;
  pending_bits_ = 0;
}

}  // namespace scanforge::e57
