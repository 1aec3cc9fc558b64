#include "common/formats/e57/compressed_vector_writer.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "common/formats/e57/byte_order.h"

namespace scanforge::e57 {
namespace {

constexpr size_t kSectionHeaderSize = 32;
constexpr size_t kMaxPacketSize = 65536;  // the 16-bit "length - 1" of packet headers
constexpr size_t kDataPacketHeaderSize = 6;
constexpr size_t kIndexPacketHeaderSize = 16;
constexpr size_t kIndexEntrySize = 16;
constexpr size_t kMaxIndexEntries = 2048;  // the standard's limit for one index packet
// Few enough that a packet always has room for a chunk of every field.
constexpr size_t kMaxFields = 1000;

size_t Align4(size_t n) { return (n + 3) & ~size_t{3}; }

}  // namespace

CompressedVectorWriter::CompressedVectorWriter(PagedWriter* file, std::vector<FieldCodec> fields)
    : file_(file) {
  uint64_t record_bits = 0;
  for (const FieldCodec& codec : fields) {
    packers_.emplace_back(codec);
    record_bits += codec.bits();
  }
  packet_payload_ = kMaxPacketSize - 3 - kDataPacketHeaderSize - 2 * fields.size();
  // A chunk fills a sixteenth of a packet, so packets leave the writer at least 7/8 full.
  chunk_records_ = std::max<size_t>(1, packet_payload_ / 2 / std::max<uint64_t>(record_bits, 1));
  // Each packer may also hold up to a word of bits from before the chunk.
  chunk_bytes_ = (chunk_records_ * record_bits + 7) / 8 + 8 * fields.size();
}

absl::StatusOr<std::unique_ptr<CompressedVectorWriter>> CompressedVectorWriter::Begin(
    PagedWriter* file, std::vector<FieldCodec> fields) {
  if (fields.empty() || fields.size() > kMaxFields) {
    return absl::InvalidArgumentError(absl::StrCat("a compressed vector needs 1 to ", kMaxFields,
                                                   " fields, not ", fields.size()));
  }
  if (absl::Status s = file->AppendZeros(Align4(file->logical_size()) - file->logical_size());
      !s.ok()) {
    return s;
  }
  auto writer =
      std::unique_ptr<CompressedVectorWriter>(new CompressedVectorWriter(file, std::move(fields)));
  writer->section_start_ = file->logical_size();
  // Placeholder: the lengths and offsets are patched in by Finish().
  if (absl::Status s = file->AppendZeros(kSectionHeaderSize); !s.ok()) return s;
  return writer;
}

absl::Status CompressedVectorWriter::EndChunk(size_t records) {
  if (records > chunk_records_) {
    return absl::InternalError(
        absl::StrCat("chunk of ", records, " records, at most ", chunk_records_, " fit"));
  }
  records_ += records;
  size_t ready = 0;
  for (const BitPacker& packer : packers_) ready += packer.ready().size();
  if (ready + chunk_bytes_ > packet_payload_) return WriteDataPacket();
  return absl::OkStatus();
}

absl::Status CompressedVectorWriter::WriteDataPacket() {
  const uint64_t offset = file_->logical_size();
  const size_t streams = packers_.size();
  size_t length = kDataPacketHeaderSize + 2 * streams;
  for (const BitPacker& packer : packers_) length += packer.ready().size();
  packet_.assign(Align4(length), 0);
  packet_[0] = 1;  // data packet; flags 0
  StoreLittle(packet_.data() + 2, static_cast<uint16_t>(packet_.size() - 1));
  StoreLittle(packet_.data() + 4, static_cast<uint16_t>(streams));
  size_t at = kDataPacketHeaderSize + 2 * streams;
  for (size_t i = 0; i < streams; ++i) {
    const absl::Span<const char> bytes = packers_[i].ready();
    StoreLittle(packet_.data() + kDataPacketHeaderSize + 2 * i,
                static_cast<uint16_t>(bytes.size()));
    std::copy(bytes.begin(), bytes.end(), packet_.begin() + at);
    at += bytes.size();
    packers_[i].ClearReady();
  }
  if (absl::Status s = file_->Append(packet_); !s.ok()) return s;

  if (first_data_packet_ == 0) first_data_packet_ = offset;
  // The index stays one packet: when full, every other entry goes and the stride doubles.
  if (data_packets_ % index_stride_ == 0) {
    if (index_.size() == kMaxIndexEntries) {
      for (size_t i = 0; i < index_.size() / 2; ++i) index_[i] = index_[2 * i];
      index_.resize(index_.size() / 2);
      index_stride_ *= 2;
    }
    if (data_packets_ % index_stride_ == 0) {
      index_.emplace_back(records_before_packet_, LogicalToPhysical(offset));
    }
  }
  ++data_packets_;
  records_before_packet_ = records_;
  return absl::OkStatus();
}

absl::Status CompressedVectorWriter::WriteIndexPacket() {
  packet_.assign(kIndexPacketHeaderSize + kIndexEntrySize * index_.size(), 0);
  packet_[0] = 0;  // index packet, level 0: its entries point at data packets
  StoreLittle(packet_.data() + 2, static_cast<uint16_t>(packet_.size() - 1));
  StoreLittle(packet_.data() + 4, static_cast<uint16_t>(index_.size()));
  for (size_t i = 0; i < index_.size(); ++i) {
    char* entry = packet_.data() + kIndexPacketHeaderSize + kIndexEntrySize * i;
    StoreLittle(entry, index_[i].first);
    StoreLittle(entry + 8, index_[i].second);
  }
  return file_->Append(packet_);
}

absl::StatusOr<uint64_t> CompressedVectorWriter::Finish() {
  size_t ready = 0;
  for (BitPacker& packer : packers_) {
    packer.Finish();
    ready += packer.ready().size();
  }
  // Even an empty vector has a data packet: readers expect the data offset to point at one.
  if (ready > 0 || data_packets_ == 0) {
    if (absl::Status s = WriteDataPacket(); !s.ok()) return s;
  }
  const uint64_t index_offset = file_->logical_size();
  if (absl::Status s = WriteIndexPacket(); !s.ok()) return s;

  char header[kSectionHeaderSize] = {};
  header[0] = 1;  // compressed vector section
  StoreLittle(header + 8, file_->logical_size() - section_start_);
  StoreLittle(header + 16, LogicalToPhysical(first_data_packet_));
  StoreLittle(header + 24, LogicalToPhysical(index_offset));
  if (absl::Status s = file_->Patch(section_start_, header); !s.ok()) return s;
  return LogicalToPhysical(section_start_);
}

}  // namespace scanforge::e57
