#include "common/survey/tile_block.h"

#include <zstd.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "absl/base/internal/endian.h"
#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

constexpr char kMagic[4] = {'S', 'F', 'T', 'B'};
constexpr uint8_t kUncheckedVersion = 1;
constexpr uint8_t kVersion = 2;
constexpr size_t kUncheckedHeaderBytes = 4 + 1 + 4 + 4;
constexpr size_t kHeaderBytes = kUncheckedHeaderBytes + 4;
// Fast compression: ingest must keep up with the readers (>= 10 M points/s on 2 cores).
constexpr int kZstdLevel = 1;
// A zstd frame (RFC 8878, 3.1.1): magic number, then the frame header descriptor, whose bit 2
// says whether the frame ends in a content checksum.
constexpr uint32_t kZstdFrameMagic = 0xFD2FB528;
constexpr uint8_t kContentChecksumFlag = 1 << 2;

size_t AttributeBytesPerPoint(uint32_t fields) {
  size_t bytes = 0;
  if (fields & kFieldIntensity) bytes += sizeof(uint16_t);
  if (fields & kFieldColor) bytes += 3;
  if (fields & kFieldRowColumn) bytes += 2 * sizeof(int32_t);
  if (fields & kFieldClassification) bytes += 1;
  return bytes;
}

template <typename T>
void Put(std::string* out, const T* values, size_t n) {
  out->append(reinterpret_cast<const char*>(values), n * sizeof(T));
}

template <typename T>
const char* Take(const char* in, std::vector<T>* values, size_t n) {
  values->resize(n);
  std::memcpy(values->data(), in, n * sizeof(T));
  return in + n * sizeof(T);
}

struct CctxFree {
  void operator()(ZSTD_CCtx* cctx) const { ZSTD_freeCCtx(cctx); }
};

// Appends `raw` to `out` as one zstd frame with its content checksum.
void AppendFrame(ZSTD_CCtx* cctx, const std::string& raw, std::string* out) {
  const size_t at = out->size();
  out->resize(at + ZSTD_compressBound(raw.size()));
  const size_t compressed =
      ZSTD_compress2(cctx, out->data() + at, out->size() - at, raw.data(), raw.size());
  out->resize(at + compressed);  // ZSTD_compress2 cannot fail with a compressBound buffer
}

bool FrameHasChecksum(absl::string_view frame) {
  return frame.size() > 4 && absl::little_endian::Load32(frame.data()) == kZstdFrameMagic &&
         (static_cast<uint8_t>(frame[4]) & kContentChecksumFlag) != 0;
}

// The content of the one zstd frame `frame`, `expected` bytes long; false when it is not that.
bool Decompress(absl::string_view frame, size_t expected, std::string* raw) {
  raw->resize(expected);
  const size_t got = ZSTD_decompress(raw->data(), raw->size(), frame.data(), frame.size());
  return !ZSTD_isError(got) && got == expected;
}

void TakeCoordinates(const char* in, size_t n, const Eigen::Vector3d& origin, PointBlock* block) {
  std::vector<double>* axes[3] = {&block->x, &block->y, &block->z};
  for (int axis = 0; axis < 3; ++axis) {
    axes[axis]->resize(n);
    const double o = origin[axis];
    double* out = axes[axis]->data();
    for (size_t i = 0; i < n; ++i) {
      float offset;
      std::memcpy(&offset, in + i * sizeof(float), sizeof(float));
      out[i] = o + offset;
    }
    in += n * sizeof(float);
  }
}

void TakeAttributes(const char* in, size_t n, PointBlock* block) {
  if (block->has(kFieldIntensity)) {
    std::vector<uint16_t> intensity;
    in = Take(in, &intensity, n);
    block->intensity.resize(n);
    for (size_t i = 0; i < n; ++i) block->intensity[i] = intensity[i] / 65535.f;
  }
  if (block->has(kFieldColor)) {
    in = Take(in, &block->red, n);
    in = Take(in, &block->green, n);
    in = Take(in, &block->blue, n);
  }
  if (block->has(kFieldRowColumn)) {
    in = Take(in, &block->row, n);
    in = Take(in, &block->column, n);
  }
  if (block->has(kFieldClassification)) Take(in, &block->classification, n);
}

}  // namespace

std::string EncodeTileBlock(const PointBlock& points, const Eigen::Vector3d& origin) {
  const size_t n = points.size();
  std::string coordinates;
  coordinates.reserve(n * 3 * sizeof(float));
  std::vector<float> offsets(n);
  const std::vector<double>* axes[3] = {&points.x, &points.y, &points.z};
  for (int axis = 0; axis < 3; ++axis) {
    for (size_t i = 0; i < n; ++i) offsets[i] = static_cast<float>((*axes[axis])[i] - origin[axis]);
    Put(&coordinates, offsets.data(), n);
  }
  std::string attributes(sizeof(uint32_t), '\0');
  absl::little_endian::Store32(attributes.data(), points.fields);
  attributes.reserve(attributes.size() + n * AttributeBytesPerPoint(points.fields));
  if (points.has(kFieldIntensity)) {
    std::vector<uint16_t> intensity(n);
    for (size_t i = 0; i < n; ++i) {
      intensity[i] =
          static_cast<uint16_t>(std::lround(std::clamp(points.intensity[i], 0.f, 1.f) * 65535.f));
    }
    Put(&attributes, intensity.data(), n);
  }
  if (points.has(kFieldColor)) {
    Put(&attributes, points.red.data(), n);
    Put(&attributes, points.green.data(), n);
    Put(&attributes, points.blue.data(), n);
  }
  if (points.has(kFieldRowColumn)) {
    Put(&attributes, points.row.data(), n);
    Put(&attributes, points.column.data(), n);
  }
  if (points.has(kFieldClassification)) Put(&attributes, points.classification.data(), n);

  const std::unique_ptr<ZSTD_CCtx, CctxFree> cctx(ZSTD_createCCtx());
  ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_compressionLevel, kZstdLevel);
  ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_checksumFlag, 1);
  std::string out(kHeaderBytes, '\0');
  std::memcpy(out.data(), kMagic, 4);
  out[4] = static_cast<char>(kVersion);
  absl::little_endian::Store32(out.data() + 5, static_cast<uint32_t>(n));
  absl::little_endian::Store32(out.data() + 9, points.fields);
  AppendFrame(cctx.get(), coordinates, &out);
  absl::little_endian::Store32(out.data() + 13, static_cast<uint32_t>(out.size() - kHeaderBytes));
  AppendFrame(cctx.get(), attributes, &out);
  return out;
}

bool TileBlockSelfChecked(absl::string_view bytes) {
  return bytes.size() >= kHeaderBytes && std::memcmp(bytes.data(), kMagic, 4) == 0 &&
         static_cast<uint8_t>(bytes[4]) >= kVersion;
}

absl::StatusOr<PointBlock> DecodeTileBlock(absl::string_view bytes, const Eigen::Vector3d& origin,
                                           absl::string_view what, TileColumns columns) {
  auto corrupt = [&](absl::string_view why) {
    return absl::DataLossError(absl::StrCat(what, ": corrupt tile block: ", why));
  };
  if (bytes.size() < kUncheckedHeaderBytes || std::memcmp(bytes.data(), kMagic, 4) != 0) {
    return corrupt("bad magic");
  }
  const uint8_t version = static_cast<uint8_t>(bytes[4]);
  if (version != kVersion && version != kUncheckedVersion) return corrupt("unknown version");
  const size_t n = absl::little_endian::Load32(bytes.data() + 5);
  const uint32_t fields = absl::little_endian::Load32(bytes.data() + 9);
  PointBlock block;
  block.fields = columns == TileColumns::kAll ? fields : 0;
  const size_t coordinate_bytes = n * 3 * sizeof(float);
  const size_t attribute_bytes = n * AttributeBytesPerPoint(fields);
  std::string raw;
  if (version == kUncheckedVersion) {
    if (!Decompress(bytes.substr(kUncheckedHeaderBytes), coordinate_bytes + attribute_bytes,
                    &raw)) {
      return corrupt("payload does not decompress");
    }
    TakeCoordinates(raw.data(), n, origin, &block);
    if (columns == TileColumns::kAll) TakeAttributes(raw.data() + coordinate_bytes, n, &block);
    return block;
  }
  if (bytes.size() < kHeaderBytes) return corrupt("truncated header");
  const size_t frame_bytes = absl::little_endian::Load32(bytes.data() + 13);
  if (frame_bytes > bytes.size() - kHeaderBytes) return corrupt("truncated coordinates");
  // A frame whose flag was flipped off would decompress unchecked: both must carry the checksum.
  const absl::string_view coordinate_frame = bytes.substr(kHeaderBytes, frame_bytes);
  const absl::string_view attribute_frame = bytes.substr(kHeaderBytes + frame_bytes);
  if (!FrameHasChecksum(coordinate_frame) ||
      !Decompress(coordinate_frame, coordinate_bytes, &raw)) {
    return corrupt("coordinates do not decompress or fail their checksum");
  }
  TakeCoordinates(raw.data(), n, origin, &block);
  if (columns == TileColumns::kAll) {
    if (!FrameHasChecksum(attribute_frame) ||
        !Decompress(attribute_frame, sizeof(uint32_t) + attribute_bytes, &raw)) {
      return corrupt("attributes do not decompress or fail their checksum");
    }
    // The header's fields are outside the checksums; their checked copy must agree.
    if (absl::little_endian::Load32(raw.data()) != fields) return corrupt("fields disagree");
    TakeAttributes(raw.data() + sizeof(uint32_t), n, &block);
  }
  return block;
}

}  // namespace scanforge
