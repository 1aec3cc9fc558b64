#ifndef SCANFORGE_COMMON_FORMATS_E57_COMPRESSED_VECTOR_WRITER_H_
#define SCANFORGE_COMMON_FORMATS_E57_COMPRESSED_VECTOR_WRITER_H_

// Writes a compressed vector's binary section as records arrive: a section header (patched at
// the end, when lengths are known), data packets of at most 64 KiB that each carry the next bytes
// of every field's bytestream, and an index packet. Memory is one packet's worth of records.

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "common/formats/e57/bitpack.h"
#include "common/formats/e57/paged_file.h"

namespace scanforge::e57 {

class CompressedVectorWriter {
 public:
  // Starts the section at the end of `file`, 4-byte aligned like every packet after it.
  static absl::StatusOr<std::unique_ptr<CompressedVectorWriter>> Begin(
      PagedWriter* file, std::vector<FieldCodec> fields);

  // Put a chunk of at most chunk_records() records into every field, then call EndChunk(): that
  // keeps each packet within 64 KiB.
  size_t chunk_records() const { return chunk_records_; }
  BitPacker& field(size_t i) { return packers_[i]; }
  absl::Status EndChunk(size_t records);

  // Writes what is left, the index packet and the section header. Returns the section's
  // physical offset, which the XML names.
  absl::StatusOr<uint64_t> Finish();
  uint64_t record_count() const { return records_; }

 private:
  CompressedVectorWriter(PagedWriter* file, std::vector<FieldCodec> fields);
  absl::Status WriteDataPacket();
  absl::Status WriteIndexPacket();

  PagedWriter* file_;
  std::vector<BitPacker> packers_;
  uint64_t section_start_ = 0;  // logical
  size_t chunk_records_ = 1;
  size_t chunk_bytes_ = 0;     // the most one chunk can add to the packers
  size_t packet_payload_ = 0;  // bytestream bytes one packet can carry
  uint64_t records_ = 0;
  uint64_t records_before_packet_ = 0;  // records whose bits all precede the next packet's
  uint64_t first_data_packet_ = 0;      // logical; 0 until one is written
  uint64_t data_packets_ = 0;
  // (first record, physical offset) of every index_stride_-th data packet.
  std::vector<std::pair<uint64_t, uint64_t>> index_;
  uint64_t index_stride_ = 1;
  std::vector<char> packet_;
};

}  // namespace scanforge::e57

#endif  // SCANFORGE_COMMON_FORMATS_E57_COMPRESSED_VECTOR_WRITER_H_
