#ifndef SCANFORGE_COMMON_FORMATS_E57_E57_MODEL_H_
#define SCANFORGE_COMMON_FORMATS_E57_E57_MODEL_H_

// What the XML of an E57 file says about its scans (the data3D vector), both ways: parsed and
// checked for what a reader relies on (a prototype it can decode, complete coordinates, sane
// limits), and rendered for a writer.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/types/span.h"
#include "common/formats/e57/bitpack.h"
#include "common/formats/e57/xml_tree.h"
#include "common/geometry/pose.h"

namespace scanforge::e57 {

struct Range {
  double minimum = 0;
  double maximum = 0;
};

// One terminal of a compressed vector's prototype: one bytestream.
struct PrototypeField {
  std::string name;  // path below the prototype, "/"-joined for nested structures
  bool extension = false;
  FieldCodec codec;
  // The values the field declares it holds (for a Float, only when it says).
  std::optional<Range> declared;
};

struct E57Scan {
  std::string name;
  std::string guid;
  Pose pose;
  uint64_t section_offset = 0;  // physical offset of the compressed vector's binary section
  uint64_t record_count = 0;
  std::vector<PrototypeField> prototype;
  std::optional<Range> intensity_limits;
  std::optional<Range> color_limits[3];                  // red, green, blue
  std::optional<int64_t> row_maximum, column_maximum;    // from indexBounds
  std::optional<std::array<Range, 3>> cartesian_bounds;  // x, y, z: written, not read
};

// Reads the data3D vector of an <e57Root>. Errors name the scan and element at fault.
absl::StatusOr<std::vector<E57Scan>> ParseE57Scans(const XmlElement& root);

// The prototype field with this E57 name, or -1.
int FindField(const E57Scan& scan, absl::string_view name);

// The XML section of a file holding these scans, with an empty images2D vector; the opposite of
// ParseE57Scans. `creation_gps_seconds` is the file's creation time in GPS seconds.
std::string RenderE57Xml(absl::Span<const E57Scan> scans, absl::string_view file_guid,
                         double creation_gps_seconds);

}  // namespace scanforge::e57

#endif  // SCANFORGE_COMMON_FORMATS_E57_E57_MODEL_H_
