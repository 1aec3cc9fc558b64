#ifndef SCANFORGE_TOOLS_SIMULATE_BINARY_POINT_WRITER_H_
#define SCANFORGE_TOOLS_SIMULATE_BINARY_POINT_WRITER_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"

namespace scanforge::simulate {

// points.sfb, the simulator's own structured-scan format (README.md has the layout): scans with
// their poses, points in the scan frame as float32 (7 um at 120 m) with every attribute column
// the scan declares. Written at disk speed with no encoding, for benchmarks and for tools that
// want raw columns; the survey feeds it like any other PointWriter.
absl::StatusOr<std::unique_ptr<PointWriter>> OpenBinaryPointWriter(const std::string& path);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_BINARY_POINT_WRITER_H_
