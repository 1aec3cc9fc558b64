#ifndef SCANFORGE_TESTS_FORMATS_E57_E57_TEST_UTIL_H_
#define SCANFORGE_TESTS_FORMATS_E57_E57_TEST_UTIL_H_

// Helpers shared by the E57 tests: read a whole file into memory, make synthetic scans.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"
#include "common/formats/e57/byte_order.h"
#include "common/formats/e57/e57_reader.h"
#include "common/formats/e57/e57_writer.h"
#include "common/formats/e57/paged_file.h"
#include "common/formats/point_reader.h"
#include "common/points/point_block.h"

namespace scanforge::e57_test {

inline std::string SharedE57(const std::string& name) {
  return std::string(SCANFORGE_SHARED_DATA) + "/e57/" + name;
}

// A scratch file of this test process, removed (with its ".partial") when the object goes: ctest
// runs the tests of one binary as parallel processes, which must not share files.
class TempFile {
 public:
  explicit TempFile(const std::string& name)
      : path_(::testing::TempDir() + "/e57_" + std::to_string(getpid()) + "_" + name) {}
  ~TempFile() {
    std::remove(path_.c_str());
    std::remove((path_ + ".partial").c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

struct ScanData {
  ScanInfo info;
  PointBlock points;
};

inline void Append(const PointBlock& from, PointBlock* to) {
  to->fields = from.fields;
  to->x.insert(to->x.end(), from.x.begin(), from.x.end());
  to->y.insert(to->y.end(), from.y.begin(), from.y.end());
  to->z.insert(to->z.end(), from.z.begin(), from.z.end());
  to->intensity.insert(to->intensity.end(), from.intensity.begin(), from.intensity.end());
  to->red.insert(to->red.end(), from.red.begin(), from.red.end());
  to->green.insert(to->green.end(), from.green.begin(), from.green.end());
  to->blue.insert(to->blue.end(), from.blue.begin(), from.blue.end());
  to->row.insert(to->row.end(), from.row.begin(), from.row.end());
  to->column.insert(to->column.end(), from.column.begin(), from.column.end());
}

// Every scan and point of an E57 input, read `block_points` at a time.
inline absl::StatusOr<std::vector<ScanData>> ReadAll(std::unique_ptr<ByteSource> source,
                                                     size_t block_points = 4096) {
  absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenE57Reader(std::move(source));
  if (!reader.ok()) return reader.status();
  std::vector<ScanData> scans;
  while (true) {
    absl::StatusOr<std::optional<ScanInfo>> info = (*reader)->NextScan();
    if (!info.ok()) return info.status();
    if (!info->has_value()) return scans;
    ScanData& scan = scans.emplace_back();
    scan.info = **info;
    scan.points.Reset(scan.info.fields);
    PointBlock block;
    while (true) {
      absl::StatusOr<size_t> n = (*reader)->Read(block_points, &block);
      if (!n.ok()) return n.status();
      if (*n == 0) break;
      if (*n != block.size() || *n > block_points) {
        return absl::InternalError("Read returned a count that is not the block's size");
      }
      Append(block, &scan.points);
    }
  }
}

inline absl::StatusOr<std::vector<ScanData>> ReadAllFile(const std::string& path,
                                                         size_t block_points = 4096) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return source.status();
  return ReadAll(*std::move(source), block_points);
}

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-INFINITY);
  void Add(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

inline Box BoundsOf(const PointBlock& b) {
  Box box;
  for (size_t i = 0; i < b.size(); ++i) box.Add({b.x[i], b.y[i], b.z[i]});
  return box;
}

// A deterministic scan of `n` points in a 100 m cube around the scanner, with every field.
inline PointBlock SyntheticPoints(size_t n, uint32_t fields, int64_t columns, uint32_t seed) {
  PointBlock b;
  b.Reset(fields);
  uint64_t state = 0x9e3779b97f4a7c15ull * (seed + 1);
  const auto next = [&state] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  const auto unit = [&] { return static_cast<double>(next() >> 11) / 9007199254740992.0; };
  for (size_t i = 0; i < n; ++i) {
    b.x.push_back(unit() * 100 - 50);
    b.y.push_back(unit() * 100 - 50);
    b.z.push_back(unit() * 20 - 2);
    if (fields & kFieldIntensity) b.intensity.push_back(static_cast<float>(unit()));
    if (fields & kFieldColor) {
      b.red.push_back(static_cast<uint8_t>(next()));
      b.green.push_back(static_cast<uint8_t>(next()));
      b.blue.push_back(static_cast<uint8_t>(next()));
    }
    if (fields & kFieldRowColumn) {
      b.row.push_back(static_cast<int32_t>(i / columns));
      b.column.push_back(static_cast<int32_t>(i % columns));
    }
  }
  return b;
}

// A copy of points [begin, end) of a block.
inline PointBlock Slice(const PointBlock& b, size_t begin, size_t end) {
  PointBlock s;
  s.Reset(b.fields);
  const auto copy = [&](const auto& from, auto& to) {
    if (!from.empty()) to.assign(from.begin() + begin, from.begin() + end);
  };
  copy(b.x, s.x);
  copy(b.y, s.y);
  copy(b.z, s.z);
  copy(b.intensity, s.intensity);
  copy(b.red, s.red);
  copy(b.green, s.green);
  copy(b.blue, s.blue);
  copy(b.row, s.row);
  copy(b.column, s.column);
  return s;
}

// Test-name suffixes for tests run in each coordinate encoding.
inline std::string CoordinatesName(
    const ::testing::TestParamInfo<E57WriterOptions::Coordinates>& info) {
  switch (info.param) {
    case E57WriterOptions::Coordinates::kFloat:
      return "Float";
    case E57WriterOptions::Coordinates::kDouble:
      return "Double";
    case E57WriterOptions::Coordinates::kScaledInteger:
      break;
  }
  return "ScaledInteger";
}

// The logical bytes of a paged file (checksums dropped, not checked).
inline std::string Unpage(const std::string& physical) {
  std::string logical;
  for (size_t at = 0; at + e57::kPageSize <= physical.size(); at += e57::kPageSize) {
    logical.append(physical, at, e57::kPagePayload);
  }
  return logical;
}

// Logical bytes as pages with good checksums, the last page zero-padded.
inline std::string Repage(std::string logical) {
  logical.resize((logical.size() + e57::kPagePayload - 1) / e57::kPagePayload * e57::kPagePayload);
  std::string physical;
  for (size_t at = 0; at < logical.size(); at += e57::kPagePayload) {
    physical.append(logical, at, e57::kPagePayload);
    char crc[4];
    e57::StoreBig32(crc, e57::Crc32c(absl::MakeConstSpan(logical.data() + at, e57::kPagePayload)));
    physical.append(crc, 4);
  }
  return physical;
}

struct E57Header {
  uint64_t physical_length, xml_offset, xml_length, page_size;
};

inline E57Header HeaderOf(const std::string& logical) {
  return {e57::LoadLittle<uint64_t>(logical.data() + 16),
          e57::LoadLittle<uint64_t>(logical.data() + 24),
          e57::LoadLittle<uint64_t>(logical.data() + 32),
          e57::LoadLittle<uint64_t>(logical.data() + 40)};
}

inline std::string XmlOf(const std::string& physical) {
  const std::string logical = Unpage(physical);
  const E57Header h = HeaderOf(logical);
  return logical.substr(*e57::PhysicalToLogical(h.xml_offset), h.xml_length);
}

// The file with its XML replaced by edit(XML), header and checksums made consistent: a file
// whose only lie is what the edit makes the XML say.
template <typename Edit>
std::string WithXml(const std::string& physical, Edit edit) {
  std::string logical = Unpage(physical);
  const E57Header h = HeaderOf(logical);
  const uint64_t at = *e57::PhysicalToLogical(h.xml_offset);
  const std::string xml = edit(logical.substr(at, h.xml_length));
  logical.resize(at);
  logical += xml;
  const uint64_t pages = (logical.size() + e57::kPagePayload - 1) / e57::kPagePayload;
  e57::StoreLittle<uint64_t>(logical.data() + 16, pages * e57::kPageSize);
  e57::StoreLittle<uint64_t>(logical.data() + 32, xml.size());
  return Repage(std::move(logical));
}

// The file with logical bytes overwritten, checksums made good again.
inline std::string WithBytes(const std::string& physical, uint64_t logical_offset,
                             const std::string& bytes) {
  std::string logical = Unpage(physical);
  logical.replace(logical_offset, bytes.size(), bytes);
  return Repage(std::move(logical));
}

}  // namespace scanforge::e57_test

#endif  // SCANFORGE_TESTS_FORMATS_E57_E57_TEST_UTIL_H_
