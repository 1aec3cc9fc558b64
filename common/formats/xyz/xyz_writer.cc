#include "common/formats/xyz/xyz_writer.h"

#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "common/formats/partial_file.h"

namespace scanforge {
namespace {

constexpr size_t kFlushBytes = 1 << 20;
// Metres. Bounds the fixed-point text of a coordinate (and keeps its 4 decimals meaningful).
constexpr double kMaxCoordinate = 1e9;
constexpr uint32_t kOptionalColumns = kFieldIntensity | kFieldColor;

std::string FieldNames(uint32_t fields) {
  std::string names;
  if (fields & kFieldIntensity) names = "intensity";
  if (fields & kFieldColor) absl::StrAppend(&names, names.empty() ? "" : " and ", "colour");
  return names;
}

class XyzWriter final : public PointWriter {
 public:
  XyzWriter(std::string path, std::unique_ptr<PartialFile> file, const XyzWriterOptions& options)
      : path_(std::move(path)),
        file_(std::move(file)),
        columns_(options.columns),
        separator_(options.separator) {}

  absl::Status BeginScan(const ScanInfo& scan) override;
  absl::Status Write(const PointBlock& block) override;
  absl::Status Finish() override;

 private:
  absl::Status Flush();

  const std::string path_;
  std::unique_ptr<PartialFile> file_;  // null once finished
  std::optional<uint32_t> columns_;
  const char separator_;
  std::string buffer_;

  bool in_scan_ = false;
  std::string scan_name_;
  bool identity_ = true;
  Eigen::Isometry3d to_world_ = Eigen::Isometry3d::Identity();
};

absl::Status XyzWriter::Flush() {
  if (absl::Status s = file_->Write(buffer_); !s.ok()) return s;
  buffer_.clear();
  return absl::OkStatus();
}

absl::Status XyzWriter::BeginScan(const ScanInfo& scan) {
  if (file_ == nullptr) return absl::FailedPreconditionError(path_ + ": already finished");
  if (!scan.pose.rotation.coeffs().allFinite() || scan.pose.rotation.norm() == 0 ||
      !scan.pose.translation.allFinite()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path_, ": scan '", scan.name, "' has a non-finite pose"));
  }
  if (!columns_) columns_ = scan.fields & kOptionalColumns;
  if (const uint32_t missing = *columns_ & ~scan.fields; missing != 0) {
    return absl::InvalidArgumentError(absl::StrCat(path_, ": scan '", scan.name, "' has no ",
                                                   FieldNames(missing),
                                                   ", which the file's columns include"));
  }
  scan_name_ = scan.name;
  identity_ = scan.pose.IsIdentity();
  to_world_ = scan.pose.ToIsometry();
  in_scan_ = true;
  return absl::OkStatus();
}

absl::Status XyzWriter::Write(const PointBlock& block) {
  if (!in_scan_) return absl::FailedPreconditionError(path_ + ": Write before BeginScan");
  if (const uint32_t missing = *columns_ & ~block.fields; missing != 0) {
    return absl::InvalidArgumentError(absl::StrCat(path_, ": scan '", scan_name_,
                                                   "': a block has no ", FieldNames(missing),
                                                   ", which the file's columns include"));
  }
  const bool intensity = (*columns_ & kFieldIntensity) != 0;
  const bool color = (*columns_ & kFieldColor) != 0;
  for (size_t i = 0; i < block.size(); ++i) {
    Eigen::Vector3d p(block.x[i], block.y[i], block.z[i]);
    if (!identity_) p = to_world_ * p;
    if (!(p.cwiseAbs().maxCoeff() < kMaxCoordinate)) {
      return absl::InvalidArgumentError(absl::StrCat(
          path_, ": scan '", scan_name_, "': point ", i, " of a block is at (", p.x(), ", ", p.y(),
          ", ", p.z(), ") in the world: not finite or over ", kMaxCoordinate, " m"));
    }
    // At most 3 x 16 + 8 + 12 characters under kMaxCoordinate.
    char line[96];
    char* out = line;
    char* const end = line + sizeof line;
    for (int k = 0; k < 3; ++k) {
      if (k > 0) *out++ = separator_;
      out = std::to_chars(out, end, p[k], std::chars_format::fixed, 4).ptr;
    }
    if (intensity) {
      const float level = block.intensity[i];
      if (!(level >= 0 && level <= 1)) {
        return absl::InvalidArgumentError(absl::StrCat(path_, ": scan '", scan_name_, "': point ",
                                                       i, " of a block: intensity ", level,
                                                       " is outside [0, 1]"));
      }
      *out++ = separator_;
      out = std::to_chars(out, end, level, std::chars_format::fixed, 5).ptr;
    }
    if (color) {
      for (uint8_t c : {block.red[i], block.green[i], block.blue[i]}) {
        *out++ = separator_;
        out = std::to_chars(out, end, c).ptr;
      }
    }
    *out++ = '\n';
    buffer_.append(line, out);
    if (buffer_.size() >= kFlushBytes) {
      if (absl::Status s = Flush(); !s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

absl::Status XyzWriter::Finish() {
  if (file_ == nullptr) return absl::FailedPreconditionError(path_ + ": already finished");
  in_scan_ = false;
  absl::Status status = Flush();
  if (status.ok()) status = file_->Commit();
  file_.reset();
  return status;
}

}  // namespace

absl::StatusOr<std::unique_ptr<PointWriter>> OpenXyzWriter(const std::string& path,
                                                           const XyzWriterOptions& options) {
  if (options.separator != ' ' && options.separator != '\t' && options.separator != ',' &&
      options.separator != ';') {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": the separator must be a space, a tab, ',' or ';'"));
  }
  if (options.columns && (*options.columns & ~kOptionalColumns) != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": the optional columns are kFieldIntensity and kFieldColor"));
  }
  absl::StatusOr<std::unique_ptr<PartialFile>> file = PartialFile::Create(path);
  if (!file.ok()) return file.status();
  return std::make_unique<XyzWriter>(path, *std::move(file), options);
}

}  // namespace scanforge
