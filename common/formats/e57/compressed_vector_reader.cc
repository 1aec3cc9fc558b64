#include "common/formats/e57/compressed_vector_reader.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "common/formats/e57/byte_order.h"

namespace scanforge::e57 {
namespace {

constexpr uint64_t kSectionHeaderSize = 32;
constexpr uint8_t kCompressedVectorSection = 1;
constexpr uint8_t kIndexPacket = 0;
constexpr uint8_t kDataPacket = 1;
constexpr uint8_t kEmptyPacket = 2;
constexpr uint64_t kPacketHeaderSize = 4;  // type, a byte, 16-bit length - 1: common to all
constexpr uint64_t kDataPacketHeaderSize = 6;
constexpr uint64_t kIndexPacketHeaderSize = 16;
constexpr uint64_t kMaxPacketBits = uint64_t{65536} * 8;

}  // namespace

absl::Status CompressedVectorReader::Error(uint64_t logical_offset,
                                           absl::string_view message) const {
  return absl::InvalidArgumentError(
      absl::StrCat("byte offset ", LogicalToPhysical(logical_offset), ": ", message));
}

absl::StatusOr<std::unique_ptr<CompressedVectorReader>> CompressedVectorReader::Open(
    PagedReader* file, const E57Scan& scan) {
  const std::optional<uint64_t> start = PhysicalToLogical(scan.section_offset);
  if (!start.has_value() || *start > file->logical_size() ||
      file->logical_size() - *start < kSectionHeaderSize) {
    return absl::InvalidArgumentError(absl::StrCat("points fileOffset ", scan.section_offset,
                                                   " is not a section offset in this file (",
                                                   file->physical_size(), " bytes)"));
  }
  auto reader = std::unique_ptr<CompressedVectorReader>(new CompressedVectorReader(file, scan));
  char header[kSectionHeaderSize];
  if (absl::Status s = file->Read(*start, absl::MakeSpan(header)); !s.ok()) return s;
  if (static_cast<uint8_t>(header[0]) != kCompressedVectorSection) {
    return reader->Error(*start, absl::StrCat("section id is ", static_cast<uint8_t>(header[0]),
                                              ", not 1 (compressed vector)"));
  }
  const uint64_t length = LoadLittle<uint64_t>(header + 8);
  const uint64_t data_physical = LoadLittle<uint64_t>(header + 16);
  if (length < kSectionHeaderSize || length > file->logical_size() - *start) {
    return reader->Error(*start, absl::StrCat("section length ", length,
                                              " does not fit in the file after its offset"));
  }
  reader->section_end_ = *start + length;
  reader->cache_.reserve(kCachedPackets);

  uint64_t record_bits = 0;
  for (const PrototypeField& field : scan.prototype) record_bits += field.codec.bits();
  // Counting a record as at least one bit bounds the work a small file can ask for: only a
  // prototype of constants, which no scanner writes, would need less.
  const uint64_t most_records = length * 8 / std::max<uint64_t>(record_bits, 1);
  if (scan.record_count > most_records) {
    return reader->Error(
        *start, absl::StrCat("recordCount ", scan.record_count, " is more than the ", length,
                             "-byte section can hold (", most_records, " records of ", record_bits,
                             " bits)"));
  }
  reader->records_per_step_ =
      std::clamp<uint64_t>(kMaxPacketBits / std::max<uint64_t>(record_bits, 1), 64, 4096);

  uint64_t first_packet = reader->section_end_;
  if (scan.record_count > 0) {
    const std::optional<uint64_t> data = PhysicalToLogical(data_physical);
    if (!data.has_value() || *data < *start + kSectionHeaderSize || *data >= reader->section_end_) {
      return reader->Error(
          *start, absl::StrCat("data offset ", data_physical, " is not inside the section"));
    }
    first_packet = *data;
  }
  for (const PrototypeField& field : scan.prototype) {
    reader->streams_.emplace_back(field.codec);
    reader->streams_.back().next_packet = first_packet;
  }
  return reader;
}

absl::Status CompressedVectorReader::LoadPacket(uint64_t offset, Packet* packet) {
  packet->offset = offset;
  packet->is_data = false;
  if (section_end_ - offset < kPacketHeaderSize) {
    return Error(offset, "packet header runs past the end of the section");
  }
  char header[kPacketHeaderSize];
  if (absl::Status s = file_->Read(offset, absl::MakeSpan(header)); !s.ok()) return s;
  const uint8_t type = static_cast<uint8_t>(header[0]);
  const uint64_t length = uint64_t{LoadLittle<uint16_t>(header + 2)} + 1;
  if (length > section_end_ - offset) {
    return Error(offset,
                 absl::StrCat("packet of ", length, " bytes runs past the end of the section"));
  }
  packet->end = offset + length;
  if (type == kIndexPacket || type == kEmptyPacket) {
    const uint64_t least = type == kIndexPacket ? kIndexPacketHeaderSize : kPacketHeaderSize;
    if (length < least)
      return Error(offset, absl::StrCat("packet of ", length, " bytes is too short"));
    return absl::OkStatus();
  }
  if (type != kDataPacket) return Error(offset, absl::StrCat("unknown packet type ", type));

  packet->bytes.resize(length);
  if (absl::Status s = file_->Read(offset, absl::MakeSpan(packet->bytes)); !s.ok()) return s;
  const size_t streams = streams_.size();
  if (length < kDataPacketHeaderSize || LoadLittle<uint16_t>(packet->bytes.data() + 4) != streams) {
    return Error(offset, absl::StrCat("data packet does not have the prototype's ", streams,
                                      " bytestreams"));
  }
  uint64_t at = kDataPacketHeaderSize + 2 * streams;
  if (at > length) return Error(offset, "data packet too short for its bytestream lengths");
  packet->buffer_offsets.resize(streams);
  packet->buffer_lengths.resize(streams);
  for (size_t i = 0; i < streams; ++i) {
    packet->buffer_lengths[i] =
        LoadLittle<uint16_t>(packet->bytes.data() + kDataPacketHeaderSize + 2 * i);
    packet->buffer_offsets[i] = static_cast<uint32_t>(at);
    at += packet->buffer_lengths[i];
  }
  if (at > length) {
    return Error(offset,
                 absl::StrCat("data packet buffers need ", at, " bytes, the packet has ", length));
  }
  packet->is_data = true;
  return absl::OkStatus();
}

absl::StatusOr<const CompressedVectorReader::Packet*> CompressedVectorReader::Fetch(
    uint64_t offset) {
  ++uses_;
  Packet* slot = nullptr;
  for (Packet& packet : cache_) {
    if (packet.end > 0 && packet.offset == offset) {
      packet.last_use = uses_;
      return &packet;
    }
    if (slot == nullptr || packet.last_use < slot->last_use) slot = &packet;
  }
  if (cache_.size() < kCachedPackets) slot = &cache_.emplace_back();
  slot->end = 0;  // until it loads, it caches nothing
  if (absl::Status s = LoadPacket(offset, slot); !s.ok()) {
    slot->end = 0;
    return s;
  }
  slot->last_use = uses_;
  return slot;
}

absl::Status CompressedVectorReader::Advance(int field) {
  Stream& stream = streams_[field];
  while (true) {
    if (stream.next_packet >= section_end_) {
      return Error(section_end_,
                   absl::StrCat("field ", scan_.prototype[field].name, ": the section ends after ",
                                stream.decoded, " of ", scan_.record_count, " records"));
    }
    absl::StatusOr<const Packet*> packet = Fetch(stream.next_packet);
    if (!packet.ok()) return packet.status();
    stream.next_packet = (*packet)->end;
    if ((*packet)->is_data) {
      stream.unpacker.Append(
          absl::MakeConstSpan((*packet)->bytes.data() + (*packet)->buffer_offsets[field],
                              (*packet)->buffer_lengths[field]));
      return absl::OkStatus();
    }
  }
}

absl::Status CompressedVectorReader::ReadField(int field, absl::Span<double> out) {
  Stream& stream = streams_[field];
  if (out.size() > scan_.record_count - stream.decoded) {
    return absl::InternalError(absl::StrCat("field ", scan_.prototype[field].name, ": ", out.size(),
                                            " values asked past the record count"));
  }
  size_t done = 0;
  while (done < out.size()) {
    const uint64_t available = stream.unpacker.available();
    if (available == 0) {
      if (absl::Status s = Advance(field); !s.ok()) return s;
      continue;
    }
    const size_t take = static_cast<size_t>(std::min<uint64_t>(available, out.size() - done));
    if (absl::Status s = stream.unpacker.Decode(out.subspan(done, take), stream.decoded); !s.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("field ", scan_.prototype[field].name, ": ", s.message()));
    }
    done += take;
    stream.decoded += take;
  }
  return absl::OkStatus();
}

}  // namespace scanforge::e57
