#ifndef SCANFORGE_COMMON_FORMATS_E57_BITPACK_H_
#define SCANFORGE_COMMON_FORMATS_E57_BITPACK_H_

// The E57 bit-pack codec (ASTM E2807 §9.9), the only codec the standard defines. Each field of a
// compressed vector's records is its own bytestream: integers as (value - minimum) in the fewest
// bits that hold maximum - minimum, packed least-significant bit first, and floats as
// little-endian IEEE 754. A stream is one continuous run of bits, however the writer cut it into
// packets.

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "absl/types/span.h"

namespace scanforge::e57 {

enum class Encoding { kInteger, kScaledInteger, kFloat, kDouble };

// How one prototype field is stored.
struct FieldCodec {
  Encoding encoding = Encoding::kInteger;
  int64_t minimum = 0;  // integer kinds: bounds of the stored integer
  int64_t maximum = 0;
  double scale = 1.0;  // scaled integers: value = stored * scale + offset
  double offset = 0.0;

  bool is_integer() const {
    return encoding == Encoding::kInteger || encoding == Encoding::kScaledInteger;
  }
  // Bits one value takes: 0 when minimum == maximum.
  int bits() const;
  // Writers pack into words of 1, 2, 4 or 8 bytes and end each stream on a whole word, as the
  // reference implementation does (its reader decodes whole words only).
  int word_bytes() const;
};

// Decodes one field's stream from the buffers of successive data packets, keeping only what is
// not decoded yet.
class BitUnpacker {
 public:
  explicit BitUnpacker(const FieldCodec& codec);

  void Append(absl::Span<const char> bytes);
  // How many values what was appended holds in full (unbounded for a field of zero bits).
  uint64_t available() const;
  // Decodes out.size() <= available() values: integers as stored, scaled integers scaled, floats
  // widened. An integer above the declared maximum (corruption: the bits allow it, the bounds do
  // not) is an error naming its record, `first_record` being the record of out[0].
  absl::Status Decode(absl::Span<double> out, uint64_t first_record);

 private:
  static constexpr size_t kPadding = 16;  // zeros after the data, so word loads never overrun

  FieldCodec codec_;
  int bits_;
  std::vector<uint8_t> data_;  // undecoded bytes, then kPadding zeros
  size_t size_ = 0;            // bytes of data_ that are stream data
  uint64_t bit_ = 0;           // position of the next value in data_
};

// Encodes one field's values into its stream.
class BitPacker {
 public:
  explicit BitPacker(const FieldCodec& codec);

  // `stored` must lie within the codec's bounds (integer kinds).
  void PutInteger(int64_t stored) {
    if (bits_ == 0) return;
    accumulator_ |= static_cast<unsigned __int128>(static_cast<uint64_t>(stored) -
                                                   static_cast<uint64_t>(codec_.minimum))
                    << pending_bits_;
    pending_bits_ += bits_;
    if (pending_bits_ >= 64) FlushWord();
  }
  void PutFloat(double value);

  // Whole words ready to go into a packet; bits of a word not yet full stay behind.
  absl::Span<const char> ready() const { return bytes_; }
  void ClearReady() { bytes_.clear(); }
  // Ends the stream: the last partial word, zero-padded, becomes ready.
  void Finish();

 private:
  void FlushWord();

  FieldCodec codec_;
  int bits_;
  std::vector<char> bytes_;
  unsigned __int128 accumulator_ = 0;
  int pending_bits_ = 0;
};

}  // namespace scanforge::e57

#endif  // SCANFORGE_COMMON_FORMATS_E57_BITPACK_H_
