#include "common/formats/ptx/ptx_reader.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "common/util/numbers.h"

namespace scanforge {
namespace {

constexpr int kMaxValues = 7;  // x y z intensity r g b
// Reservation cap: a block's size is the caller's, not the header's, to bound memory.
constexpr size_t kReserveLimit = 1 << 16;

// A field from the input for an error message: escaped, and cut short if long.
std::string Quote(absl::string_view field) {
  constexpr size_t kShown = 40;
  return absl::StrCat("'", absl::CEscape(field.substr(0, kShown)),
                      field.size() > kShown ? "...'" : "'");
}

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

bool IsBlankLine(absl::string_view line) { return std::all_of(line.begin(), line.end(), IsBlank); }

// The numbers on a line, separated by spaces or tabs.
struct ParsedLine {
  int count = 0;          // kMaxValues + 1 when there are more
  absl::string_view bad;  // the first token that is not a number
};

ParsedLine ParseNumbers(absl::string_view line, double* values) {
  ParsedLine parsed;
  const char* p = line.data();
  const char* const end = p + line.size();
  while (true) {
    while (p < end && IsBlank(*p)) ++p;
    if (p == end) return parsed;
    if (parsed.count == kMaxValues) {
      ++parsed.count;
      return parsed;
    }
    const auto [next, error] = DecimalFromChars(p, end, values[parsed.count]);
    if (error != std::errc() || (next < end && !IsBlank(*next))) {
      const char* token_end = p;
      while (token_end < end && !IsBlank(*token_end)) ++token_end;
      parsed.bad = absl::string_view(p, token_end - p);
      return parsed;
    }
    ++parsed.count;
    p = next;
  }
}

bool IsPlaceholder(int count, const double* v) {
  return (count == 3 || count == 4 || count == 7) && v[0] == 0 && v[1] == 0 && v[2] == 0;
}

class PtxReader final : public PointReader {
 public:
  explicit PtxReader(std::unique_ptr<ByteSource> source)
      : source_(std::move(source)), stream_(source_.get()) {}

  absl::StatusOr<std::optional<ScanInfo>> NextScan() override;
  absl::StatusOr<size_t> Read(size_t max_points, PointBlock* block) override;

 private:
  std::string Located(int64_t line, absl::string_view message) const {
    return absl::StrCat(source_->name(), ": line ", line, ": ", message);
  }
  absl::Status Error(absl::string_view message) const {
    return absl::InvalidArgumentError(Located(line_, message));
  }

  absl::StatusOr<int64_t> ParseDimension(absl::string_view line, absl::string_view what) const;
  absl::Status ReadHeaderNumbers(int want, absl::string_view what, double* values);
  absl::Status ReadPose(ScanInfo* scan);
  absl::Status NextPointLine(int64_t cell, absl::string_view* line);
  absl::StatusOr<int> ParsePoint(absl::string_view line, double* values) const;
  absl::Status ReadToFirstPoint();
  absl::Status AddPoint(const double* values, int64_t cell, PointBlock* block) const;

  std::unique_ptr<ByteSource> source_;
  ByteStream stream_;
  int64_t line_ = 0;  // number of the last line read
  int scans_ = 0;

  // The current scan.
  bool in_scan_ = false;
  uint32_t fields_ = 0;
  int64_t header_line_ = 0;
  int64_t rows_ = 0;
  int64_t columns_ = 0;
  int64_t cells_ = 0;
  int64_t next_cell_ = 0;
  int values_per_point_ = 0;
  int64_t first_point_line_ = 0;
  // The first real point, read ahead by NextScan for Read to return.
  bool has_pending_ = false;
  double pending_[kMaxValues];
  int64_t pending_cell_ = 0;
};

absl::StatusOr<int64_t> PtxReader::ParseDimension(absl::string_view line,
                                                  absl::string_view what) const {
  const char* begin = line.data();
  const char* end = begin + line.size();
  while (begin < end && IsBlank(*begin)) ++begin;
  while (end > begin && IsBlank(end[-1])) --end;
  int64_t value = 0;
  const auto [next, error] = std::from_chars(begin, end, value);
  if (begin == end || error != std::errc() || next != end || value < 1 || value > kPtxMaxPoints) {
    return Error(absl::StrCat("the number of ", what, " must be a whole number from 1 to ",
                              kPtxMaxPoints, ", not ",
                              Quote(absl::string_view(begin, end - begin))));
  }
  return value;
}

absl::Status PtxReader::ReadHeaderNumbers(int want, absl::string_view what, double* values) {
  absl::string_view line;
  absl::StatusOr<bool> more = stream_.ReadLine(&line);
  if (!more.ok()) return more.status();
  if (!*more) {
    return absl::DataLossError(
        Located(line_ + 1, absl::StrCat("input ends in the header of scan ", scans_, " (line ",
                                        header_line_, "), before the ", what)));
  }
  ++line_;
  const ParsedLine parsed = ParseNumbers(line, values);
  if (!parsed.bad.empty()) {
    return Error(absl::StrCat(what, ": ", Quote(parsed.bad), " is not a number"));
  }
  if (parsed.count != want) {
    return Error(absl::StrCat(
        what, ": ", parsed.count > kMaxValues ? "more than 7" : absl::StrCat(parsed.count),
        " values, expected ", want));
  }
  for (int i = 0; i < want; ++i) {
    if (!std::isfinite(values[i])) return Error(absl::StrCat(what, ": NaN or infinite value"));
  }
  return absl::OkStatus();
}

absl::Status PtxReader::ReadPose(ScanInfo* scan) {
  double v[kMaxValues];
  if (absl::Status s = ReadHeaderNumbers(3, "scanner position", v); !s.ok()) return s;
  for (const char* axis : {"scanner axis X", "scanner axis Y", "scanner axis Z"}) {
    if (absl::Status s = ReadHeaderNumbers(3, axis, v); !s.ok()) return s;
  }
  // Row-vector convention: the file's matrix is the transpose of the column-vector one.
  Eigen::Matrix4d m;
  const int64_t matrix_line = line_ + 1;
  for (int row = 0; row < 4; ++row) {
    const std::string what = absl::StrCat("row ", row + 1, " of the 4x4 transform");
    if (absl::Status s = ReadHeaderNumbers(4, what, v); !s.ok()) return s;
    for (int column = 0; column < 4; ++column) m(column, row) = v[column];
  }
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  const double off_orthonormal =
      (rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double off_affine =
      std::max((m.row(3).head<3>().cwiseAbs().maxCoeff()), std::abs(m(3, 3) - 1));
  if (!(off_orthonormal <= kPtxRigidTolerance) || rotation.determinant() < 0 ||
      !(off_affine <= 1e-6)) {
    return absl::InvalidArgumentError(Located(
        matrix_line,
        absl::StrCat("the 4x4 transform (lines ", matrix_line, "-", matrix_line + 3,
                     ") is not a rotation and translation: rows 1-3 must be orthonormal within ",
                     kPtxRigidTolerance, " (off by ", off_orthonormal, "), right-handed (det ",
                     rotation.determinant(), "), and end in 0; row 4 must end in 1")));
  }
  scan->pose.rotation = Eigen::Quaterniond(rotation).normalized();
  scan->pose.translation = m.col(3).head<3>();
  scan->origin = scan->pose.translation;
  return absl::OkStatus();
}

absl::Status PtxReader::NextPointLine(int64_t cell, absl::string_view* line) {
  absl::StatusOr<bool> more = stream_.ReadLine(line);
  if (!more.ok()) return more.status();
  if (!*more) {
    return absl::DataLossError(Located(
        line_ + 1,
        absl::StrCat("input ends after ", cell, " of the ", cells_, " point lines of scan ", scans_,
                     " (", columns_, " columns x ", rows_, " rows, line ", header_line_, ")")));
  }
  ++line_;
  return absl::OkStatus();
}

absl::StatusOr<int> PtxReader::ParsePoint(absl::string_view line, double* values) const {
  const ParsedLine parsed = ParseNumbers(line, values);
  if (!parsed.bad.empty()) return Error(absl::StrCat(Quote(parsed.bad), " is not a number"));
  if (parsed.count > kMaxValues) {
    return Error("more than 7 values; a point is x y z intensity [r g b]");
  }
  for (int i = 0; i < parsed.count; ++i) {
    if (!std::isfinite(values[i])) return Error("NaN or infinite value");
  }
  return parsed.count;
}

// Whether the scan has colour must be known before its first point is returned, but leading
// placeholders may be written short ("0 0 0 0.5" in a scan of 7-value points): read on to the
// first real point and hold it for Read. Holding it, rather than seeking back, keeps the cost
// linear in a file of many small scans.
absl::Status PtxReader::ReadToFirstPoint() {
  has_pending_ = false;
  int placeholder_values = 0;
  while (next_cell_ < cells_) {
    absl::string_view text;
    if (absl::Status s = NextPointLine(next_cell_, &text); !s.ok()) return s;
    absl::StatusOr<int> count = ParsePoint(text, pending_);
    if (!count.ok()) return count.status();
    ++next_cell_;
    if (!IsPlaceholder(*count, pending_)) {
      if (*count != 4 && *count != 7) {
        return Error(absl::StrCat(*count, " values; a point is x y z intensity [r g b]"));
      }
      values_per_point_ = *count;
      first_point_line_ = line_;
      pending_cell_ = next_cell_ - 1;
      has_pending_ = true;
      return absl::OkStatus();
    }
    if (placeholder_values == 0) placeholder_values = *count;
  }
  values_per_point_ = placeholder_values == 7 ? 7 : 4;
  return absl::OkStatus();
}

absl::Status PtxReader::AddPoint(const double* v, int64_t cell, PointBlock* block) const {
  if (!(v[3] >= 0 && v[3] <= 1)) {
    return Error(absl::StrCat("intensity ", v[3], " is outside [0, 1]"));
  }
  if (values_per_point_ == 7) {
    for (int i = 4; i < 7; ++i) {
      if (!(v[i] >= 0 && v[i] <= 255) || v[i] != std::floor(v[i])) {
        return Error(absl::StrCat("colour ", v[i], " is not a whole number in [0, 255]"));
      }
    }
    block->red.push_back(static_cast<uint8_t>(v[4]));
    block->green.push_back(static_cast<uint8_t>(v[5]));
    block->blue.push_back(static_cast<uint8_t>(v[6]));
  }
  block->x.push_back(v[0]);
  block->y.push_back(v[1]);
  block->z.push_back(v[2]);
  block->intensity.push_back(static_cast<float>(v[3]));
  block->row.push_back(static_cast<int32_t>(cell % rows_));
  block->column.push_back(static_cast<int32_t>(cell / rows_));
  return absl::OkStatus();
}

absl::StatusOr<std::optional<ScanInfo>> PtxReader::NextScan() {
  // The rest of the current scan: counted, not parsed.
  has_pending_ = false;
  for (; in_scan_ && next_cell_ < cells_; ++next_cell_) {
    absl::string_view skipped;
    if (absl::Status s = NextPointLine(next_cell_, &skipped); !s.ok()) return s;
  }
  in_scan_ = false;

  absl::string_view line;
  do {
    absl::StatusOr<bool> more = stream_.ReadLine(&line);
    if (!more.ok()) return more.status();
    if (!*more) return std::nullopt;
    ++line_;
  } while (IsBlankLine(line));

  ++scans_;
  header_line_ = line_;
  absl::StatusOr<int64_t> columns = ParseDimension(line, "columns");
  if (!columns.ok()) return columns.status();
  absl::StatusOr<bool> more = stream_.ReadLine(&line);
  if (!more.ok()) return more.status();
  if (!*more) {
    return absl::DataLossError(
        Located(line_ + 1, absl::StrCat("input ends in the header of scan ", scans_, " (line ",
                                        header_line_, "), before the number of rows")));
  }
  ++line_;
  absl::StatusOr<int64_t> rows = ParseDimension(line, "rows");
  if (!rows.ok()) return rows.status();
  const bool list = *rows == 1 || *columns == 1;
  if (*columns > kPtxMaxPoints / *rows || (!list && std::max(*rows, *columns) > kPtxMaxDimension)) {
    return absl::InvalidArgumentError(Located(
        header_line_,
        absl::StrCat(*columns, " columns x ", *rows, " rows: a scan has at most ", kPtxMaxDimension,
                     " of each (unless the other is 1) and ", kPtxMaxPoints, " points")));
  }

  ScanInfo scan;
  scan.name = absl::StrCat("scan ", scans_);
  if (absl::Status s = ReadPose(&scan); !s.ok()) return s;
  columns_ = *columns;
  rows_ = *rows;
  cells_ = *columns * *rows;
  next_cell_ = 0;
  if (absl::Status s = ReadToFirstPoint(); !s.ok()) return s;
  fields_ = kFieldIntensity | kFieldRowColumn | (values_per_point_ == 7 ? kFieldColor : 0u);
  in_scan_ = true;

  scan.fields = fields_;
  scan.rows = rows_;
  scan.columns = columns_;
  return scan;
}

absl::StatusOr<size_t> PtxReader::Read(size_t max_points, PointBlock* block) {
  block->Reset(in_scan_ ? fields_ : 0);
  if (!in_scan_) return 0;
  block->Reserve(std::min<uint64_t>(
      {max_points, static_cast<uint64_t>(cells_ - next_cell_ + has_pending_), kReserveLimit}));
  if (has_pending_ && max_points > 0) {
    has_pending_ = false;
    if (absl::Status s = AddPoint(pending_, pending_cell_, block); !s.ok()) return s;
  }
  double v[kMaxValues];
  while (block->size() < max_points && next_cell_ < cells_) {
    const int64_t cell = next_cell_;
    absl::string_view line;
    if (absl::Status s = NextPointLine(cell, &line); !s.ok()) return s;
    ++next_cell_;
    absl::StatusOr<int> count = ParsePoint(line, v);
    if (!count.ok()) return count.status();
    if (IsPlaceholder(*count, v)) continue;
    if (*count != values_per_point_) {
      return Error(
          absl::StrCat(*count, " values, but this scan's first point (line ", first_point_line_,
                       ") has ", values_per_point_,
                       values_per_point_ == 7 ? " (x y z intensity r g b)" : " (x y z intensity)"));
    }
    if (absl::Status s = AddPoint(v, cell, block); !s.ok()) return s;
  }
  return block->size();
}

}  // namespace

absl::StatusOr<std::unique_ptr<PointReader>> OpenPtxReader(std::unique_ptr<ByteSource> source) {
  return std::make_unique<PtxReader>(std::move(source));
}

}  // namespace scanforge
