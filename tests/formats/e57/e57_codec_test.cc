// The layers under the reader and writer: page checksums and offsets, the paged file, bit-packing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <random>

#include "common/formats/e57/bitpack.h"
#include "common/formats/e57/paged_file.h"
#include "tests/formats/e57/e57_test_util.h"

namespace scanforge::e57 {
namespace {

TEST(Crc32c, KnownValues) {
  EXPECT_EQ(Crc32c(absl::MakeConstSpan("123456789", 9)), 0xE3069283u);
  EXPECT_EQ(Crc32c({}), 0u);
  const std::string zeros(32, '\0');
  EXPECT_EQ(Crc32c(zeros), 0x8A9136AAu);  // RFC 3720 B.4
  EXPECT_EQ(Crc32cWithoutInstruction(absl::MakeConstSpan("123456789", 9)), 0xE3069283u);
  EXPECT_EQ(Crc32cWithoutInstruction(zeros), 0x8A9136AAu);
}

TEST(Crc32c, InstructionAndTablesAgreeAtEveryLengthAndAlignment) {
  std::mt19937 random(57);
  std::string bytes(3000, '\0');
  for (char& c : bytes) c = static_cast<char>(random());
  for (size_t start = 0; start < 9; ++start) {
    for (size_t length : {0, 1, 7, 8, 9, 15, 16, 17, 1020, 2990}) {
      const absl::Span<const char> span(bytes.data() + start, length);
      EXPECT_EQ(Crc32c(span), Crc32cWithoutInstruction(span)) << start << " " << length;
    }
  }
}

TEST(PagedFile, OffsetMapping) {
  EXPECT_EQ(LogicalToPhysical(0), 0u);
  EXPECT_EQ(LogicalToPhysical(1019), 1019u);
  EXPECT_EQ(LogicalToPhysical(1020), 1024u);
  EXPECT_EQ(LogicalToPhysical(2040), 2048u);
  EXPECT_EQ(PhysicalToLogical(1024), 1020u);
  EXPECT_FALSE(PhysicalToLogical(1020).has_value());
  EXPECT_FALSE(PhysicalToLogical(2047).has_value());
  for (uint64_t l : {0ull, 1ull, 1019ull, 1020ull, 123456789ull}) {
    EXPECT_EQ(PhysicalToLogical(LogicalToPhysical(l)), l);
  }
}

TEST(PagedFile, WritesPatchesAndReadsBack) {
  const e57_test::TempFile temp("paged.bin");
  const std::string& path = temp.path();
  std::mt19937 random(7);
  std::string expected;
  {
    absl::StatusOr<std::unique_ptr<PagedWriter>> writer = PagedWriter::Create(path);
    ASSERT_TRUE(writer.ok()) << writer.status();
    while (expected.size() < 300'000) {
      std::string piece(random() % 5000, '\0');
      for (char& c : piece) c = static_cast<char>(random());
      ASSERT_TRUE((*writer)->Append(piece).ok());
      expected += piece;
    }
    // Patches on flushed pages, across a page boundary, and in the buffer.
    for (uint64_t at : {0ull, 1015ull, 100'000ull, expected.size() - 10ull}) {
      const std::string patch = "PATCHED!";
      ASSERT_TRUE((*writer)->Patch(at, patch).ok());
      expected.replace(at, patch.size(), patch);
    }
    EXPECT_FALSE((*writer)->Patch(expected.size() - 2, "xyz").ok());
    EXPECT_EQ((*writer)->physical_size_when_closed() % kPageSize, 0u);
    ASSERT_TRUE((*writer)->Close().ok());
  }
  const std::string bytes = e57_test::FileBytes(path);
  ASSERT_EQ(bytes.size() % kPageSize, 0u);
  ASSERT_GE(bytes.size() / kPageSize * kPagePayload, expected.size());
  std::unique_ptr<ByteSource> source = MemorySource(bytes);
  absl::StatusOr<std::unique_ptr<PagedReader>> reader = PagedReader::Open(source.get());
  ASSERT_TRUE(reader.ok()) << reader.status();
  // Reads of every size and alignment, in an order that exercises the one-page cache.
  for (int i = 0; i < 2000; ++i) {
    const uint64_t at = random() % expected.size();
    std::string got(std::min<uint64_t>(random() % 3000, expected.size() - at), '\0');
    ASSERT_TRUE((*reader)->Read(at, absl::MakeSpan(got)).ok());
    ASSERT_EQ(got, expected.substr(at, got.size())) << at;
  }
  std::string past(10, '\0');
  EXPECT_EQ((*reader)->Read((*reader)->logical_size() - 5, absl::MakeSpan(past)).code(),
            absl::StatusCode::kOutOfRange);
}

TEST(PagedFile, RejectsPartialPages) {
  std::unique_ptr<ByteSource> source = MemorySource(std::string(1500, '\0'), "half.e57");
  absl::StatusOr<std::unique_ptr<PagedReader>> reader = PagedReader::Open(source.get());
  ASSERT_FALSE(reader.ok());
  EXPECT_NE(reader.status().message().find("half.e57: size 1500"), std::string::npos);
}

FieldCodec IntegerCodec(int64_t minimum, int64_t maximum) {
  return FieldCodec{Encoding::kInteger, minimum, maximum};
}

TEST(Bitpack, Widths) {
  EXPECT_EQ(IntegerCodec(5, 5).bits(), 0);
  EXPECT_EQ(IntegerCodec(0, 1).bits(), 1);
  EXPECT_EQ(IntegerCodec(0, 2).bits(), 2);
  EXPECT_EQ(IntegerCodec(-262144, 262143).bits(), 19);
  EXPECT_EQ(IntegerCodec(0, 255).bits(), 8);
  EXPECT_EQ(IntegerCodec(0, 256).bits(), 9);
  EXPECT_EQ(IntegerCodec(INT64_MIN, INT64_MAX).bits(), 64);
  EXPECT_EQ(IntegerCodec(0, 255).word_bytes(), 1);
  EXPECT_EQ(IntegerCodec(0, 1 << 19).word_bytes(), 4);
  EXPECT_EQ(FieldCodec{Encoding::kFloat}.bits(), 32);
  EXPECT_EQ(FieldCodec{Encoding::kDouble}.bits(), 64);
}

// Packs values, cuts the stream into pieces of random size (as packets would) and decodes it in
// requests of random size: the values must come back, whatever the cuts.
void CheckRoundTrip(const FieldCodec& codec, const std::vector<double>& values,
                    std::mt19937& random) {
  BitPacker packer(codec);
  for (double v : values) {
    if (codec.is_integer()) {
      packer.PutInteger(static_cast<int64_t>(v));
    } else {
      packer.PutFloat(v);
    }
  }
  packer.Finish();
  const std::string stream(packer.ready().begin(), packer.ready().end());
  EXPECT_EQ(stream.size() % codec.word_bytes(), 0u) << "streams end on a whole word";
  EXPECT_EQ(stream.size(), (values.size() * codec.bits() + 8 * codec.word_bytes() - 1) /
                               (8 * codec.word_bytes()) * codec.word_bytes());

  BitUnpacker unpacker(codec);
  size_t fed = 0, decoded = 0;
  std::vector<double> out;
  while (decoded < values.size()) {
    if (unpacker.available() == 0 || (fed < stream.size() && random() % 3 == 0)) {
      ASSERT_LT(fed, stream.size()) << "ran out of stream";
      const size_t n = std::min<size_t>(1 + random() % 40, stream.size() - fed);
      unpacker.Append(absl::MakeConstSpan(stream.data() + fed, n));
      fed += n;
      continue;
    }
    const size_t n =
        std::min<uint64_t>({unpacker.available(), 1 + random() % 50, values.size() - decoded});
    out.resize(n);
    ASSERT_TRUE(unpacker.Decode(absl::MakeSpan(out), decoded).ok());
    for (size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], values[decoded + i]) << decoded + i;
    decoded += n;
  }
}

TEST(Bitpack, IntegerRoundTripsAtEveryWidth) {
  std::mt19937 random(11);
  for (int bits = 0; bits <= 64; ++bits) {
    SCOPED_TRACE(bits);
    // Bounds whose span needs exactly `bits` bits, anchored at a negative minimum.
    const int64_t minimum = bits == 64 ? INT64_MIN : -12345;
    const uint64_t span = bits == 0 ? 0 : bits == 64 ? ~0ull : (1ull << bits) - 1;
    const int64_t maximum = static_cast<int64_t>(static_cast<uint64_t>(minimum) + span);
    const FieldCodec codec = IntegerCodec(minimum, maximum);
    ASSERT_EQ(codec.bits(), bits);
    std::vector<double> values;
    for (int i = 0; i < 517; ++i) {
      // Past 53 bits both sides round alike to double: the high bits are what is checked there.
      const uint64_t r = std::mt19937_64(i * 131 + bits)() & span;
      values.push_back(
          static_cast<double>(static_cast<int64_t>(static_cast<uint64_t>(minimum) + r)));
    }
    values.push_back(static_cast<double>(minimum));
    CheckRoundTrip(codec, values, random);
  }
}

TEST(Bitpack, ScaledIntegerAppliesScaleAndOffset) {
  FieldCodec codec{Encoding::kScaledInteger, -100, 100, 0.5, 10.0};
  BitPacker packer(codec);
  for (int64_t v : {-100, 0, 7, 100}) packer.PutInteger(v);
  packer.Finish();
  BitUnpacker unpacker(codec);
  unpacker.Append(packer.ready());
  ASSERT_GE(unpacker.available(), 4u);
  std::vector<double> out(4);
  ASSERT_TRUE(unpacker.Decode(absl::MakeSpan(out), 0).ok());
  EXPECT_EQ(out, (std::vector<double>{-40.0, 10.0, 13.5, 60.0}));
}

TEST(Bitpack, FloatsRoundTrip) {
  std::mt19937 random(5);
  std::vector<double> values;
  for (int i = 0; i < 300; ++i) values.push_back(std::ldexp(static_cast<double>(random()), -20));
  CheckRoundTrip(FieldCodec{Encoding::kDouble}, values, random);
  for (double& v : values) v = static_cast<float>(v);
  CheckRoundTrip(FieldCodec{Encoding::kFloat}, values, random);
}

TEST(Bitpack, ValueAboveTheMaximumIsAnError) {
  // 0..2 takes two bits; the bits 0b11 spell 3, which the bounds forbid.
  BitUnpacker unpacker(IntegerCodec(0, 2));
  unpacker.Append(absl::MakeConstSpan("\x0b", 1));  // 3, 2, 0, 0 from the low bits up
  std::vector<double> out(4);
  absl::Status s = unpacker.Decode(absl::MakeSpan(out), 40);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("record 40"), std::string::npos) << s;
}

TEST(Bitpack, ZeroBitFieldsNeedNoBytes) {
  BitUnpacker unpacker(IntegerCodec(9, 9));
  std::vector<double> out(1000);
  ASSERT_GE(unpacker.available(), out.size());
  ASSERT_TRUE(unpacker.Decode(absl::MakeSpan(out), 0).ok());
  for (double v : out) ASSERT_EQ(v, 9.0);
}

}  // namespace
}  // namespace scanforge::e57
