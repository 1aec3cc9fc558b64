#include "common/formats/ptx/ptx_writer.h"

#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "common/formats/ptx/ptx_reader.h"

namespace scanforge {
namespace {

constexpr size_t kFlushBytes = 1 << 20;
// Metres. Bounds the fixed-point text of a coordinate (and keeps its 4 decimals meaningful).
constexpr double kMaxCoordinate = 1e9;

absl::Status Errno(absl::string_view what, const std::string& path) {
  return absl::InternalError(absl::StrCat("cannot ", what, " ", path, ": ", std::strerror(errno)));
}

// Shortest text that reads back as exactly `value`.
void AppendExact(double value, std::string* out) {
  char text[32];
  out->append(text, std::to_chars(text, text + sizeof text, value).ptr);
}

void AppendExactLine(std::initializer_list<double> values, std::string* out) {
  for (double value : values) {
    AppendExact(value, out);
    out->push_back(' ');
  }
  out->back() = '\n';
}

class PtxWriter final : public PointWriter {
 public:
  PtxWriter(std::string path, std::FILE* file)
      : path_(std::move(path)),
        partial_(path_ + ".partial"),
        spool_path_(partial_ + ".spool"),
        file_(file) {}
  ~PtxWriter() override;

  absl::Status BeginScan(const ScanInfo& scan) override;
  absl::Status Write(const PointBlock& block) override;
  absl::Status Finish() override;

 private:
  void AppendHeader(int64_t columns, int64_t rows);
  absl::Status Flush();
  absl::Status AppendPlaceholders(int64_t until_cell);
  absl::Status PointError(size_t i, absl::string_view message) const {
    return absl::InvalidArgumentError(
        absl::StrCat(path_, ": scan '", scan_.name, "': point ", i, " of a block: ", message));
  }
  absl::Status EndScan();
  absl::Status CopySpool();

  const std::string path_;
  const std::string partial_;
  const std::string spool_path_;
  std::FILE* file_;
  std::FILE* spool_ = nullptr;   // while a scan without a grid is written
  std::FILE* target_ = nullptr;  // where buffer_ goes: file_ or spool_
  std::string buffer_;

  bool in_scan_ = false;
  ScanInfo scan_;
  bool gridded_ = false;
  bool color_ = false;
  const char* placeholder_ = "";
  int64_t cells_ = 0;      // gridded: rows x columns
  int64_t next_cell_ = 0;  // gridded: cells written
  int64_t points_ = 0;     // not gridded: points spooled
};

PtxWriter::~PtxWriter() {
  if (spool_ != nullptr) {
    std::fclose(spool_);
    std::remove(spool_path_.c_str());
  }
  if (file_ != nullptr) {
    std::fclose(file_);
    std::remove(partial_.c_str());
  }
}

void PtxWriter::AppendHeader(int64_t columns, int64_t rows) {
  absl::StrAppend(&buffer_, columns, "\n", rows, "\n");
  const Eigen::Matrix3d r = scan_.pose.rotation.normalized().toRotationMatrix();
  const Eigen::Vector3d& t = scan_.pose.translation;
  const Eigen::Vector3d position = scan_.origin.value_or(t);
  AppendExactLine({position.x(), position.y(), position.z()}, &buffer_);
  // Row-vector convention: row i of the file's rotation is column i of R, the world direction of
  // the scan's axis i; the axis lines repeat it.
  for (int i = 0; i < 3; ++i) AppendExactLine({r(0, i), r(1, i), r(2, i)}, &buffer_);
  for (int i = 0; i < 3; ++i) AppendExactLine({r(0, i), r(1, i), r(2, i), 0.0}, &buffer_);
  AppendExactLine({t.x(), t.y(), t.z(), 1.0}, &buffer_);
}

absl::Status PtxWriter::Flush() {
  if (!buffer_.empty() &&
      std::fwrite(buffer_.data(), 1, buffer_.size(), target_) != buffer_.size()) {
    return Errno("write", target_ == file_ ? partial_ : spool_path_);
  }
  buffer_.clear();
  return absl::OkStatus();
}

// Grid cells without a point, up to `until_cell`: a gap may be most of a grid.
absl::Status PtxWriter::AppendPlaceholders(int64_t until_cell) {
  for (; next_cell_ < until_cell; ++next_cell_) {
    buffer_.append(placeholder_);
    if (buffer_.size() >= kFlushBytes) {
      if (absl::Status s = Flush(); !s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

absl::Status PtxWriter::BeginScan(const ScanInfo& scan) {
  if (file_ == nullptr) return absl::FailedPreconditionError(path_ + ": already finished");
  if (in_scan_) {
    if (absl::Status s = EndScan(); !s.ok()) return s;
  }
  if (!scan.pose.rotation.coeffs().allFinite() || scan.pose.rotation.norm() == 0 ||
      !scan.pose.translation.allFinite() || (scan.origin && !scan.origin->allFinite())) {
    return absl::InvalidArgumentError(
        absl::StrCat(path_, ": scan '", scan.name, "' has a non-finite pose or origin"));
  }
  scan_ = scan;
  color_ = (scan.fields & kFieldColor) != 0;
  placeholder_ = color_ ? "0 0 0 0.5 0 0 0\n" : "0 0 0 0.5\n";
  gridded_ = (scan.fields & kFieldRowColumn) != 0 && scan.rows > 0 && scan.columns > 0;
  if (gridded_) {
    const bool list = scan.rows == 1 || scan.columns == 1;
    if (scan.columns > kPtxMaxPoints / scan.rows ||
        (!list && std::max(scan.rows, scan.columns) > kPtxMaxDimension)) {
      return absl::InvalidArgumentError(absl::StrCat(path_, ": scan '", scan.name, "': a ",
                                                     scan.columns, " x ", scan.rows,
                                                     " grid is larger than PTX readers accept"));
    }
    cells_ = scan.rows * scan.columns;
    next_cell_ = 0;
    target_ = file_;
    AppendHeader(scan.columns, scan.rows);
  } else {
    spool_ = std::fopen(spool_path_.c_str(), "w+b");
    if (spool_ == nullptr) return Errno("create", spool_path_);
    target_ = spool_;
    points_ = 0;
  }
  in_scan_ = true;
  return absl::OkStatus();
}

absl::Status PtxWriter::Write(const PointBlock& block) {
  if (!in_scan_) return absl::FailedPreconditionError(path_ + ": Write before BeginScan");
  if ((color_ && !block.has(kFieldColor)) || (gridded_ && !block.has(kFieldRowColumn))) {
    return absl::InvalidArgumentError(absl::StrCat(
        path_, ": scan '", scan_.name, "': a block lacks the ",
        color_ && !block.has(kFieldColor) ? "colour" : "row/column", " its ScanInfo declares"));
  }
  const bool intensity = block.has(kFieldIntensity);
  for (size_t i = 0; i < block.size(); ++i) {
    if (gridded_) {
      const int64_t row = block.row[i];
      const int64_t column = block.column[i];
      if (row < 0 || row >= scan_.rows || column < 0 || column >= scan_.columns) {
        return PointError(i, absl::StrCat("row ", row, " column ", column, " is off the grid"));
      }
      const int64_t cell = column * scan_.rows + row;
      if (cell < next_cell_) {
        return PointError(i, absl::StrCat("row ", row, " column ", column,
                                          " comes after a later cell; PTX stores a grid column "
                                          "by column, rows ascending"));
      }
      if (absl::Status s = AppendPlaceholders(cell); !s.ok()) return s;
      next_cell_ = cell + 1;
    }
    const double xyz[3] = {block.x[i], block.y[i], block.z[i]};
    for (double v : xyz) {
      if (!(std::abs(v) < kMaxCoordinate)) {
        return PointError(
            i, absl::StrCat("coordinate ", v, " is not finite or over ", kMaxCoordinate, " m"));
      }
    }
    const float level = intensity ? block.intensity[i] : 0.5f;
    if (!(level >= 0 && level <= 1)) {
      return PointError(i, absl::StrCat("intensity ", level, " is outside [0, 1]"));
    }
    // At most 3 x 16 + 7 + 12 characters under kMaxCoordinate.
    char line[96];
    char* p = line;
    char* const end = line + sizeof line;
    for (double v : xyz) {
      p = std::to_chars(p, end, v, std::chars_format::fixed, 4).ptr;
      *p++ = ' ';
    }
    p = std::to_chars(p, end, level, std::chars_format::fixed, 5).ptr;
    if (color_) {
      for (uint8_t c : {block.red[i], block.green[i], block.blue[i]}) {
        *p++ = ' ';
        p = std::to_chars(p, end, c).ptr;
      }
    }
    *p++ = '\n';
    buffer_.append(line, p);
    if (buffer_.size() >= kFlushBytes) {
      if (absl::Status s = Flush(); !s.ok()) return s;
    }
  }
  if (!gridded_) {
    points_ += static_cast<int64_t>(block.size());
    if (points_ > kPtxMaxPoints) {
      return absl::InvalidArgumentError(absl::StrCat(path_, ": scan '", scan_.name, "' has over ",
                                                     kPtxMaxPoints,
                                                     " points, more than PTX "
                                                     "readers accept in one scan"));
    }
  }
  return absl::OkStatus();
}

absl::Status PtxWriter::CopySpool() {
  if (std::fflush(spool_) != 0 || std::fseek(spool_, 0, SEEK_SET) != 0) {
    return Errno("rewind", spool_path_);
  }
  std::string chunk(kFlushBytes, '\0');
  while (size_t n = std::fread(chunk.data(), 1, chunk.size(), spool_)) {
    if (std::fwrite(chunk.data(), 1, n, file_) != n) return Errno("write", partial_);
  }
  if (std::ferror(spool_)) return Errno("read", spool_path_);
  std::fclose(spool_);
  spool_ = nullptr;
  std::remove(spool_path_.c_str());
  return absl::OkStatus();
}

absl::Status PtxWriter::EndScan() {
  in_scan_ = false;
  if (gridded_) {
    if (absl::Status s = AppendPlaceholders(cells_); !s.ok()) return s;
    return Flush();
  }
  // PTX has no empty scans: one without points keeps its place and pose as a lone placeholder.
  if (points_ == 0) buffer_.append(placeholder_);
  if (absl::Status s = Flush(); !s.ok()) return s;
  target_ = file_;
  AppendHeader(std::max<int64_t>(points_, 1), 1);
  if (absl::Status s = Flush(); !s.ok()) return s;
  return CopySpool();
}

absl::Status PtxWriter::Finish() {
  if (file_ == nullptr) return absl::FailedPreconditionError(path_ + ": already finished");
  if (in_scan_) {
    if (absl::Status s = EndScan(); !s.ok()) return s;
  }
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) return Errno("flush", partial_);
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) {
    std::remove(partial_.c_str());
    return Errno("close", partial_);
  }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
    const absl::Status status = Errno("rename to", path_);
    std::remove(partial_.c_str());
    return status;
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<PointWriter>> OpenPtxWriter(const std::string& path) {
  const std::string partial = path + ".partial";
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (file == nullptr) return Errno("create", partial);
  return std::make_unique<PtxWriter>(path, file);
}

}  // namespace scanforge
