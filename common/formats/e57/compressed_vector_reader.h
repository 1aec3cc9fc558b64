#ifndef SCANFORGE_COMMON_FORMATS_E57_COMPRESSED_VECTOR_READER_H_
#define SCANFORGE_COMMON_FORMATS_E57_COMPRESSED_VECTOR_READER_H_

// Reads the records of a compressed vector's binary section (ASTM E2807 §9): a section header,
// then data packets that each carry the next bytes of every field's bytestream (index and empty
// packets in between are skipped). Each field keeps its own place in the packet sequence, so
// fields are decoded independently, a field nobody asks for costs nothing, and memory stays
// bounded however unevenly a writer spread the streams over packets.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/formats/e57/bitpack.h"
#include "common/formats/e57/e57_model.h"
#include "common/formats/e57/paged_file.h"

namespace scanforge::e57 {

class CompressedVectorReader {
 public:
  // Checks the section header against the file and the scan's record count against what the
  // section can hold. Errors carry the byte offset; the caller names the scan.
  static absl::StatusOr<std::unique_ptr<CompressedVectorReader>> Open(PagedReader* file,
                                                                      const E57Scan& scan);

  // The next out.size() values of prototype field `field`, in record order.
  absl::Status ReadField(int field, absl::Span<double> out);

  // Records per decoding step such that, for a writer that fills its packets, a step of every
  // field touches about two packets: what the packet cache holds.
  size_t records_per_step() const { return records_per_step_; }

 private:
  struct Packet {
    uint64_t offset = 0;  // logical
    uint64_t end = 0;
    bool is_data = false;
    uint64_t last_use = 0;
    std::vector<char> bytes;
    std::vector<uint32_t> buffer_offsets;  // per bytestream, into bytes
    std::vector<uint16_t> buffer_lengths;
  };
  struct Stream {
    explicit Stream(const FieldCodec& codec) : unpacker(codec) {}
    BitUnpacker unpacker;
    uint64_t next_packet = 0;  // logical offset of the packet to take bytes from next
    uint64_t decoded = 0;
  };

  CompressedVectorReader(PagedReader* file, const E57Scan& scan) : file_(file), scan_(scan) {}
  absl::Status Advance(int field);
  absl::StatusOr<const Packet*> Fetch(uint64_t offset);
  absl::Status LoadPacket(uint64_t offset, Packet* packet);
  absl::Status Error(uint64_t logical_offset, absl::string_view message) const;

  static constexpr size_t kCachedPackets = 8;

  PagedReader* file_;
  const E57Scan scan_;
  uint64_t section_end_ = 0;  // logical
  size_t records_per_step_ = 0;
  std::vector<Stream> streams_;
  std::vector<Packet> cache_;
  uint64_t uses_ = 0;
};

}  // namespace scanforge::e57

#endif  // SCANFORGE_COMMON_FORMATS_E57_COMPRESSED_VECTOR_READER_H_
