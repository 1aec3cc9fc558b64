#include "common/formats/registry.h"

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/formats/e57/e57_reader.h"
#include "common/formats/e57/e57_writer.h"
#include "common/formats/las/las_reader.h"
#include "common/formats/las/las_writer.h"
#include "common/formats/pcd/pcd_reader.h"
#include "common/formats/pcd/pcd_writer.h"
#include "common/formats/ply/ply_reader.h"
#include "common/formats/ply/ply_writer.h"
#include "common/formats/ptx/ptx_reader.h"
#include "common/formats/ptx/ptx_writer.h"
#include "common/formats/xyz/xyz_reader.h"
#include "common/formats/xyz/xyz_writer.h"

namespace scanforge {

absl::StatusOr<PointFormat> ParseFormat(absl::string_view name) {
  const std::string lower = absl::AsciiStrToLower(name);
  if (lower == "e57") return PointFormat::kE57;
  if (lower == "ptx") return PointFormat::kPtx;
  if (lower == "las") return PointFormat::kLas;
  if (lower == "ply") return PointFormat::kPly;
  if (lower == "pcd") return PointFormat::kPcd;
  if (lower == "xyz" || lower == "pts" || lower == "txt") return PointFormat::kXyz;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown point-cloud format '", name, "' (e57, ptx, las, ply, pcd, xyz)"));
}

absl::StatusOr<PointFormat> FormatOfPath(absl::string_view path) {
  const size_t dot = path.rfind('.');
  const size_t slash = path.rfind('/');
  if (dot == absl::string_view::npos || (slash != absl::string_view::npos && dot < slash)) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": no file extension to tell the point-cloud format"));
  }
  const absl::string_view extension = path.substr(dot + 1);
  if (absl::EqualsIgnoreCase(extension, "laz")) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": LAZ (compressed LAS) is not supported; decompress it to LAS"));
  }
  absl::StatusOr<PointFormat> format = ParseFormat(extension);
  if (!format.ok())
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", format.status().message()));
  return format;
}

const char* FormatName(PointFormat format) {
  switch (format) {
    case PointFormat::kE57:
      return "e57";
    case PointFormat::kPtx:
      return "ptx";
    case PointFormat::kLas:
      return "las";
    case PointFormat::kPly:
      return "ply";
    case PointFormat::kPcd:
      return "pcd";
    case PointFormat::kXyz:
      return "xyz";
  }
  return "?";
}

absl::StatusOr<std::unique_ptr<PointReader>> OpenPointReader(std::unique_ptr<ByteSource> source) {
  absl::StatusOr<PointFormat> format = FormatOfPath(source->name());
  if (!format.ok()) return format.status();
  switch (*format) {
    case PointFormat::kE57:
      return OpenE57Reader(std::move(source));
    case PointFormat::kPtx:
      return OpenPtxReader(std::move(source));
    case PointFormat::kLas:
      return OpenLasReader(std::move(source));
    case PointFormat::kPly:
      return OpenPlyReader(std::move(source));
    case PointFormat::kPcd:
      return OpenPcdReader(std::move(source));
    case PointFormat::kXyz:
      return OpenXyzReader(std::move(source));
  }
  return absl::InternalError("unreachable");
}

absl::StatusOr<std::unique_ptr<PointReader>> OpenPointReader(const std::string& path) {
  absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return source.status();
  return OpenPointReader(*std::move(source));
}

absl::StatusOr<std::unique_ptr<PointWriter>> OpenPointWriter(const std::string& path,
                                                             PointFormat format) {
  switch (format) {
    case PointFormat::kE57:
      return OpenE57Writer(path);
    case PointFormat::kPtx:
      return OpenPtxWriter(path);
    case PointFormat::kLas:
      return OpenLasWriter(path);
    case PointFormat::kPly:
      return OpenPlyWriter(path);
    case PointFormat::kPcd:
      return OpenPcdWriter(path);
    case PointFormat::kXyz:
      return OpenXyzWriter(path);
  }
  return absl::InternalError("unreachable");
}

}  // namespace scanforge
