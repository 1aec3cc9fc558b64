#ifndef SCANFORGE_TESTS_FORMATS_TESTING_SINGLE_CLOUD_H_
#define SCANFORGE_TESTS_FORMATS_TESTING_SINGLE_CLOUD_H_

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"
#include "gtest/gtest.h"

namespace scanforge {

// The one scan of a single-cloud file (LAS, PLY, PCD) and all its points.
struct Cloud {
  ScanInfo scan;
  PointBlock points;
};

// Appends every column of `from` to `to`.
inline void AppendPoints(const PointBlock& from, PointBlock* to) {
  auto add = [](const auto& a, auto& b) { b.insert(b.end(), a.begin(), a.end()); };
  add(from.x, to->x);
  add(from.y, to->y);
  add(from.z, to->z);
  add(from.intensity, to->intensity);
  add(from.red, to->red);
  add(from.green, to->green);
  add(from.blue, to->blue);
  add(from.row, to->row);
  add(from.column, to->column);
  add(from.classification, to->classification);
}

// Reads the reader's one scan in blocks of `block_size`, checking that blocks keep the reader's
// contract (size as returned, at most block_size, the scan's fields) and that no second scan
// follows.
inline absl::StatusOr<Cloud> ReadSingleCloud(absl::StatusOr<std::unique_ptr<PointReader>> reader,
                                             size_t block_size) {
  if (!reader.ok()) return reader.status();
  absl::StatusOr<std::optional<ScanInfo>> scan = (*reader)->NextScan();
  if (!scan.ok()) return scan.status();
  if (!scan->has_value()) return absl::InternalError("no scan");
  Cloud cloud;
  cloud.scan = **scan;
  cloud.points.Reset(cloud.scan.fields);
  PointBlock block;
  while (true) {
    absl::StatusOr<size_t> n = (*reader)->Read(block_size, &block);
    if (!n.ok()) return n.status();
    if (*n == 0) break;
    EXPECT_EQ(block.size(), *n);
    EXPECT_LE(*n, block_size);
    EXPECT_EQ(block.fields, cloud.scan.fields);
    AppendPoints(block, &cloud.points);
  }
  absl::StatusOr<std::optional<ScanInfo>> next = (*reader)->NextScan();
  if (!next.ok()) return next.status();
  EXPECT_FALSE(next->has_value()) << "a single-cloud format holds one scan";
  return cloud;
}

// The bytes of a file (empty when it cannot be read).
inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace scanforge

#endif  // SCANFORGE_TESTS_FORMATS_TESTING_SINGLE_CLOUD_H_
