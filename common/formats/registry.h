#ifndef SCANFORGE_COMMON_FORMATS_REGISTRY_H_
#define SCANFORGE_COMMON_FORMATS_REGISTRY_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"
#include "common/formats/point_reader.h"

namespace scanforge {

enum class PointFormat { kE57, kPtx, kLas, kPly, kPcd, kXyz };

// The format a file name says (by extension, case-insensitive): .e57 .ptx .las .ply .pcd, and
// .xyz .pts .txt for ascii XYZ. INVALID_ARGUMENT naming the file otherwise.
absl::StatusOr<PointFormat> FormatOfPath(absl::string_view path);
absl::StatusOr<PointFormat> ParseFormat(absl::string_view name);  // "e57", "las", ...
const char* FormatName(PointFormat format);

// A reader for `source`, whose name gives the format.
absl::StatusOr<std::unique_ptr<PointReader>> OpenPointReader(std::unique_ptr<ByteSource> source);
absl::StatusOr<std::unique_ptr<PointReader>> OpenPointReader(const std::string& path);
// A writer with the format's default options.
absl::StatusOr<std::unique_ptr<PointWriter>> OpenPointWriter(const std::string& path,
                                                             PointFormat format);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_REGISTRY_H_
