#include "common/survey/tile_block.h"

#include <zstd.h>

#include <cmath>
#include <cstring>

#include "absl/base/internal/endian.h"
#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

constexpr char kMagic[4] = {'S', 'F', 'T', 'B'};
constexpr uint8_t kVersion = 1;
constexpr size_t kHeaderBytes = 4 + 1 + 4 + 4;
// Fast compression: ingest must keep up with the readers (>= 10 M points/s on 2 cores).
constexpr int kZstdLevel = 1;

size_t BytesPerPoint(uint32_t fields) {
  size_t bytes = 3 * sizeof(float);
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

}  // namespace

std::string EncodeTileBlock(const PointBlock& points, const Eigen::Vector3d& origin) {
  const size_t n = points.size();
  std::string raw;
  raw.reserve(n * BytesPerPoint(points.fields));
  std::vector<float> offsets(n);
  const std::vector<double>* axes[3] = {&points.x, &points.y, &points.z};
  for (int axis = 0; axis < 3; ++axis) {
    for (size_t i = 0; i < n; ++i) offsets[i] = static_cast<float>((*axes[axis])[i] - origin[axis]);
    Put(&raw, offsets.data(), n);
  }
  if (points.has(kFieldIntensity)) {
    std::vector<uint16_t> intensity(n);
    for (size_t i = 0; i < n; ++i) {
      intensity[i] =
          static_cast<uint16_t>(std::lround(std::clamp(points.intensity[i], 0.f, 1.f) * 65535.f));
    }
    Put(&raw, intensity.data(), n);
  }
  if (points.has(kFieldColor)) {
    Put(&raw, points.red.data(), n);
    Put(&raw, points.green.data(), n);
    Put(&raw, points.blue.data(), n);
  }
  if (points.has(kFieldRowColumn)) {
    Put(&raw, points.row.data(), n);
    Put(&raw, points.column.data(), n);
  }
  if (points.has(kFieldClassification)) Put(&raw, points.classification.data(), n);

  std::string out(kHeaderBytes + ZSTD_compressBound(raw.size()), '\0');
  std::memcpy(out.data(), kMagic, 4);
  out[4] = static_cast<char>(kVersion);
  absl::little_endian::Store32(out.data() + 5, static_cast<uint32_t>(n));
  absl::little_endian::Store32(out.data() + 9, points.fields);
  const size_t compressed = ZSTD_compress(out.data() + kHeaderBytes, out.size() - kHeaderBytes,
                                          raw.data(), raw.size(), kZstdLevel);
  out.resize(kHeaderBytes + compressed);  // ZSTD_compress cannot fail with a compressBound buffer
  return out;
}

absl::StatusOr<PointBlock> DecodeTileBlock(absl::string_view bytes, const Eigen::Vector3d& origin,
                                           absl::string_view what) {
  auto corrupt = [&](absl::string_view why) {
    return absl::DataLossError(absl::StrCat(what, ": corrupt tile block: ", why));
  };
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, 4) != 0) {
    return corrupt("bad magic");
  }
  if (static_cast<uint8_t>(bytes[4]) != kVersion) return corrupt("unknown version");
  const size_t n = absl::little_endian::Load32(bytes.data() + 5);
  PointBlock block;
  block.fields = absl::little_endian::Load32(bytes.data() + 9);
  const size_t expected = n * BytesPerPoint(block.fields);
  std::string raw(expected, '\0');
  const size_t got = ZSTD_decompress(raw.data(), raw.size(), bytes.data() + kHeaderBytes,
                                     bytes.size() - kHeaderBytes);
  if (ZSTD_isError(got) || got != expected) return corrupt("payload does not decompress");

  const char* in = raw.data();
  std::vector<float> offsets;
  std::vector<double>* axes[3] = {&block.x, &block.y, &block.z};
  for (int axis = 0; axis < 3; ++axis) {
    in = Take(in, &offsets, n);
    axes[axis]->resize(n);
    for (size_t i = 0; i < n; ++i) (*axes[axis])[i] = origin[axis] + offsets[i];
  }
  if (block.has(kFieldIntensity)) {
    std::vector<uint16_t> intensity;
    in = Take(in, &intensity, n);
    block.intensity.resize(n);
    for (size_t i = 0; i < n; ++i) block.intensity[i] = intensity[i] / 65535.f;
  }
  if (block.has(kFieldColor)) {
    in = Take(in, &block.red, n);
    in = Take(in, &block.green, n);
    in = Take(in, &block.blue, n);
  }
  if (block.has(kFieldRowColumn)) {
    in = Take(in, &block.row, n);
    in = Take(in, &block.column, n);
  }
  if (block.has(kFieldClassification)) in = Take(in, &block.classification, n);
  return block;
}

}  // namespace scanforge
