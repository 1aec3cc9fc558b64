#ifndef SCANFORGE_COMMON_POINTS_POINT_BLOCK_H_
#define SCANFORGE_COMMON_POINTS_POINT_BLOCK_H_

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry/pose.h"

namespace scanforge {

// Which optional attributes a block or scan carries, as a bit set.
enum PointField : uint32_t {
  kFieldIntensity = 1u << 0,       // PointBlock::intensity, normalised to [0, 1]
  kFieldColor = 1u << 1,           // red, green, blue, 8 bits each
  kFieldRowColumn = 1u << 2,       // row, column of a structured (gridded) scan
  kFieldClassification = 1u << 3,  // ASPRS class (LAS)
};

// Points in columns: a vector per coordinate and per attribute present in `fields`; every
// present column has size() entries and absent ones are empty. Coordinates are in the frame of
// the scan the block belongs to (ScanInfo::pose maps them to the world).
struct PointBlock {
  uint32_t fields = 0;
  std::vector<double> x, y, z;
  std::vector<float> intensity;
  std::vector<uint8_t> red, green, blue;
  std::vector<int32_t> row, column;
  std::vector<uint8_t> classification;

  size_t size() const { return x.size(); }
  bool has(PointField field) const { return (fields & field) != 0; }
  // Whether every column the fields promise has size() entries; writers refuse blocks that
  // do not.
  bool ColumnsConsistent() const {
    const size_t n = size();
    return y.size() == n && z.size() == n && (!has(kFieldIntensity) || intensity.size() == n) &&
           (!has(kFieldColor) || (red.size() == n && green.size() == n && blue.size() == n)) &&
           (!has(kFieldRowColumn) || (row.size() == n && column.size() == n)) &&
           (!has(kFieldClassification) || classification.size() == n);
  }

  // Empties every column and sets the fields the block will carry.
  void Reset(uint32_t new_fields) {
    fields = new_fields;
    x.clear();
    y.clear();
    z.clear();
    intensity.clear();
    red.clear();
    green.clear();
    blue.clear();
    row.clear();
    column.clear();
    classification.clear();
  }
  void Reserve(size_t n) {
    x.reserve(n);
    y.reserve(n);
    z.reserve(n);
    if (has(kFieldIntensity)) intensity.reserve(n);
    if (has(kFieldColor)) {
      red.reserve(n);
      green.reserve(n);
      blue.reserve(n);
    }
    if (has(kFieldRowColumn)) {
      row.reserve(n);
      column.reserve(n);
    }
    if (has(kFieldClassification)) classification.reserve(n);
  }
};

// What a file says about one scan (an E57 data3D, a PTX section, a whole LAS file) before its
// points are read.
struct ScanInfo {
  std::string name;
  std::string guid;  // E57 guid when the file has one
  Pose pose;         // block coordinates -> world
  // Scanner position in the world; the pose's translation for E57/PTX, from a sidecar for formats
  // without poses. Ground segmentation and ray tracing need it.
  std::optional<Eigen::Vector3d> origin;
  std::optional<uint64_t> point_count;  // when the header says
  uint32_t fields = 0;
  int64_t rows = 0;  // structured scans: grid size, 0 when not gridded
  int64_t columns = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_POINTS_POINT_BLOCK_H_
