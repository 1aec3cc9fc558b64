#include "common/formats/xyz/xyz_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/escaping.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "common/util/numbers.h"

namespace scanforge {
namespace {

constexpr int kMaxValues = 7;  // x y z i r g b
// Reservation cap: a block's size is the caller's, not the header's, to bound memory.
constexpr size_t kReserveLimit = 1 << 16;

// A field from the input for an error message: escaped, and cut short if long.
std::string Quote(absl::string_view field) {
  constexpr size_t kShown = 40;
  return absl::StrCat("'", absl::CEscape(field.substr(0, kShown)),
                      field.size() > kShown ? "...'" : "'");
}

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

absl::string_view StripLeadingBlanks(absl::string_view line) {
  while (!line.empty() && IsBlank(line.front())) line.remove_prefix(1);
  return line;
}

// Blank lines and comments carry no point.
bool IsSkipped(absl::string_view line) {
  line = StripLeadingBlanks(line);
  return line.empty() || line.front() == '#' || absl::StartsWith(line, "//");
}

char DetectSeparator(absl::string_view line) {
  if (line.find(';') != absl::string_view::npos) return ';';
  if (line.find(',') != absl::string_view::npos) return ',';
  return 0;  // spaces and tabs
}

int ValueCount(XyzLayout layout) {
  switch (layout) {
    case XyzLayout::kXyz:
      return 3;
    case XyzLayout::kXyzIntensity:
      return 4;
    case XyzLayout::kXyzColor:
      return 6;
    case XyzLayout::kXyzIntensityColor:
      return 7;
  }
  return 0;
}

const char* Describe(XyzLayout layout) {
  switch (layout) {
    case XyzLayout::kXyz:
      return "x y z";
    case XyzLayout::kXyzIntensity:
      return "x y z i";
    case XyzLayout::kXyzColor:
      return "x y z r g b";
    case XyzLayout::kXyzIntensityColor:
      return "x y z i r g b";
  }
  return "";
}

bool HasIntensity(XyzLayout layout) {
  return layout == XyzLayout::kXyzIntensity || layout == XyzLayout::kXyzIntensityColor;
}
bool HasColor(XyzLayout layout) {
  return layout == XyzLayout::kXyzColor || layout == XyzLayout::kXyzIntensityColor;
}

// The range an intensity scale reads, mapped linearly onto [0, 1].
struct IntensityRange {
  double low;
  double high;
  const char* name;
};

IntensityRange RangeOf(XyzIntensity scale) {
  switch (scale) {
    case XyzIntensity::kAuto:
    case XyzIntensity::kUnit:
      return {0, 1, "[0, 1]"};
    case XyzIntensity::k8Bit:
      return {0, 255, "8-bit [0, 255]"};
    case XyzIntensity::k16Bit:
      return {0, 65535, "16-bit [0, 65535]"};
    case XyzIntensity::kPts:
      return {-2048, 2047, "PTS [-2048, 2047]"};
  }
  return {0, 1, ""};
}

// The numbers of a point line.
struct ParsedLine {
  int count = 0;  // kMaxValues + 1 when there are more
  enum Problem { kNone, kNotANumber, kEmptyField, kNoSeparator } problem = kNone;
  absl::string_view token;  // the field at fault
};

// Fields are separated by `separator` (';' or ','; 0 for runs of spaces and tabs), with optional
// spaces and tabs around each.
ParsedLine ParseNumbers(absl::string_view line, char separator, double* values) {
  ParsedLine parsed;
  const char* p = line.data();
  const char* const end = p + line.size();
  auto is_separator = [separator](char c) { return separator != 0 && c == separator; };
  auto fail = [&](ParsedLine::Problem problem, const char* at) {
    const char* token_end = at;
    while (token_end < end && !IsBlank(*token_end) && !is_separator(*token_end)) ++token_end;
    parsed.problem = problem;
    parsed.token = absl::string_view(at, token_end - at);
    return parsed;
  };
  while (true) {
    while (p < end && IsBlank(*p)) ++p;
    if (p == end || is_separator(*p)) {
      if (separator == 0 || (p == end && parsed.count == 0)) return parsed;
      return fail(ParsedLine::kEmptyField, p);
    }
    if (parsed.count == kMaxValues) {
      ++parsed.count;
      return parsed;
    }
    const auto [next, error] = DecimalFromChars(p, end, values[parsed.count]);
    if (error != std::errc() || (next < end && !IsBlank(*next) && !is_separator(*next))) {
      return fail(ParsedLine::kNotANumber, p);
    }
    const char* after = next;
    while (after < end && IsBlank(*after)) ++after;
    ++parsed.count;
    if (after == end) return parsed;
    if (separator != 0) {
      if (!is_separator(*after)) return fail(ParsedLine::kNoSeparator, p);
      ++after;
    }
    p = after;
  }
}

class XyzReader final : public PointReader {
 public:
  XyzReader(std::unique_ptr<ByteSource> source, const XyzReaderOptions& options)
      : source_(std::move(source)), stream_(source_.get()), options_(options) {}

  absl::StatusOr<std::optional<ScanInfo>> NextScan() override;
  absl::StatusOr<size_t> Read(size_t max_points, PointBlock* block) override;

 private:
  std::string Located(int64_t line, absl::string_view message) const {
    return absl::StrCat(source_->name(), ": line ", line, ": ", message);
  }
  absl::Status Error(absl::string_view message) const {
    return absl::InvalidArgumentError(Located(line_, message));
  }

  // The next line that is not blank or a comment; false at the end of input.
  absl::StatusOr<bool> NextDataLine(absl::string_view* line);
  absl::Status ReadCountLine();
  absl::StatusOr<int> ParsePoint(absl::string_view line, double* values) const;
  absl::Status DecideLayout();

  std::unique_ptr<ByteSource> source_;
  ByteStream stream_;
  const XyzReaderOptions options_;
  int64_t line_ = 0;  // number of the last line read
  bool scan_returned_ = false;
  bool in_scan_ = false;

  std::optional<uint64_t> pts_count_;
  int64_t pts_count_line_ = 0;
  char separator_ = 0;
  XyzLayout layout_ = XyzLayout::kXyz;
  int64_t layout_line_ = 0;
  IntensityRange intensity_ = RangeOf(XyzIntensity::kUnit);
  uint64_t points_read_ = 0;
};

absl::StatusOr<bool> XyzReader::NextDataLine(absl::string_view* line) {
  do {
    absl::StatusOr<bool> more = stream_.ReadLine(line);
    if (!more.ok() || !*more) return more;
    // A UTF-8 byte-order mark, as some Windows tools write, is not part of the first value.
    if (++line_ == 1 && absl::StartsWith(*line, "\xEF\xBB\xBF")) line->remove_prefix(3);
  } while (IsSkipped(*line));
  return true;
}

// A PTS count line, if the file starts with one; the stream is left at the first point line.
absl::Status XyzReader::ReadCountLine() {
  const uint64_t offset = stream_.offset();
  const int64_t line_number = line_;
  absl::string_view line;
  absl::StatusOr<bool> more = NextDataLine(&line);
  if (!more.ok()) return more.status();
  line = StripLeadingBlanks(line);
  while (!line.empty() && IsBlank(line.back())) line.remove_suffix(1);
  const bool single = *more && std::none_of(line.begin(), line.end(), [](char c) {
    return IsBlank(c) || c == ',' || c == ';';
  });
  if (!single) {
    stream_.Seek(offset);
    line_ = line_number;
    return absl::OkStatus();
  }
  uint64_t count = 0;
  const auto [next, error] = std::from_chars(line.data(), line.data() + line.size(), count);
  if (error != std::errc() || next != line.data() + line.size()) {
    return Error(absl::StrCat("a line with the single value ", Quote(line),
                              " is neither a point nor a PTS count (a whole number)"));
  }
  pts_count_ = count;
  pts_count_line_ = line_;
  return absl::OkStatus();
}

absl::StatusOr<int> XyzReader::ParsePoint(absl::string_view line, double* values) const {
  const ParsedLine parsed = ParseNumbers(line, separator_, values);
  const absl::string_view separator(&separator_, 1);
  switch (parsed.problem) {
    case ParsedLine::kNone:
      break;
    case ParsedLine::kNotANumber:
      return Error(absl::StrCat(Quote(parsed.token), " is not a number"));
    case ParsedLine::kEmptyField:
      return Error(absl::StrCat("an empty field between '", separator, "' separators"));
    case ParsedLine::kNoSeparator:
      return Error(absl::StrCat("no '", separator, "' after ", Quote(parsed.token),
                                " (the separator of the first point line)"));
  }
  for (int i = 0; i < std::min(parsed.count, kMaxValues); ++i) {
    if (!std::isfinite(values[i])) return Error("NaN or infinite value");
  }
  return parsed.count;
}

// The separator and layout from the first point line, and the intensity range from the first
// kXyzIntensityProbe points: looked ahead, so that the scan's fields are known before its first
// block and the choice does not depend on block sizes. The stream is left where it was.
absl::Status XyzReader::DecideLayout() {
  const uint64_t offset = stream_.offset();
  const int64_t line_number = line_;
  XyzIntensity scale = options_.intensity;
  if (scale == XyzIntensity::kAuto && pts_count_) scale = XyzIntensity::kPts;
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  double v[kMaxValues];
  absl::string_view line;
  for (int probed = 0; probed < kXyzIntensityProbe; ++probed) {
    absl::StatusOr<bool> more = NextDataLine(&line);
    if (!more.ok()) return more.status();
    if (!*more) break;
    if (probed == 0) {
      separator_ = DetectSeparator(line);
      layout_line_ = line_;
    }
    absl::StatusOr<int> count = ParsePoint(line, v);
    if (!count.ok()) return count.status();
    if (probed == 0 && !options_.layout) {
      switch (*count) {
        case 3:
          layout_ = XyzLayout::kXyz;
          break;
        case 4:
          layout_ = XyzLayout::kXyzIntensity;
          break;
        case 6:
          layout_ = XyzLayout::kXyzColor;
          break;
        case 7:
          layout_ = XyzLayout::kXyzIntensityColor;
          break;
        default:
          return Error(absl::StrCat(*count > kMaxValues ? "more than 7" : absl::StrCat(*count),
                                    " values; a point is x y z [i] [r g b]"));
      }
    }
    if (scale != XyzIntensity::kAuto || !HasIntensity(layout_)) break;
    if (*count == ValueCount(layout_)) {
      low = std::min(low, v[3]);
      high = std::max(high, v[3]);
    }
  }
  if (scale == XyzIntensity::kAuto) {
    scale = low < 0       ? XyzIntensity::kPts
            : high <= 1   ? XyzIntensity::kUnit
            : high <= 255 ? XyzIntensity::k8Bit
                          : XyzIntensity::k16Bit;
  }
  intensity_ = RangeOf(scale);
  stream_.Seek(offset);
  line_ = line_number;
  return absl::OkStatus();
}

absl::StatusOr<std::optional<ScanInfo>> XyzReader::NextScan() {
  in_scan_ = false;
  if (scan_returned_) return std::nullopt;
  scan_returned_ = true;
  if (options_.layout) layout_ = *options_.layout;
  if (absl::Status s = ReadCountLine(); !s.ok()) return s;
  if (absl::Status s = DecideLayout(); !s.ok()) return s;
  in_scan_ = true;

  ScanInfo scan;
  scan.name = std::filesystem::path(source_->name()).stem().string();
  scan.point_count = pts_count_;
  scan.fields =
      (HasIntensity(layout_) ? kFieldIntensity : 0u) | (HasColor(layout_) ? kFieldColor : 0u);
  return scan;
}

absl::StatusOr<size_t> XyzReader::Read(size_t max_points, PointBlock* block) {
  const bool intensity = HasIntensity(layout_);
  const bool color = HasColor(layout_);
  block->Reset(in_scan_ ? (intensity ? kFieldIntensity : 0u) | (color ? kFieldColor : 0u) : 0u);
  if (!in_scan_) return 0;
  block->Reserve(std::min(max_points, kReserveLimit));
  const int values = ValueCount(layout_);
  const int first_color = intensity ? 4 : 3;
  const double span = intensity_.high - intensity_.low;
  double v[kMaxValues];
  while (block->size() < max_points) {
    absl::string_view line;
    absl::StatusOr<bool> more = NextDataLine(&line);
    if (!more.ok()) return more.status();
    if (!*more) {
      in_scan_ = false;
      if (pts_count_ && points_read_ < *pts_count_) {
        return absl::DataLossError(
            Located(line_ + 1,
                    absl::StrCat("input ends after ", points_read_, " of the ", *pts_count_,
                                 " points the count line (line ", pts_count_line_, ") declares")));
      }
      break;
    }
    if (pts_count_ && points_read_ == *pts_count_) {
      return Error(absl::StrCat("more points than the ", *pts_count_, " the count line (line ",
                                pts_count_line_, ") declares"));
    }
    absl::StatusOr<int> count = ParsePoint(line, v);
    if (!count.ok()) return count.status();
    if (*count != values) {
      return Error(absl::StrCat(*count > kMaxValues ? "more than 7" : absl::StrCat(*count),
                                " values, but points here are ", Describe(layout_),
                                options_.layout
                                    ? " (as set in the options)"
                                    : absl::StrCat(" (as on line ", layout_line_, ")")));
    }
    if (intensity) {
      if (!(v[3] >= intensity_.low && v[3] <= intensity_.high)) {
        return Error(absl::StrCat(
            "intensity ", v[3], " is outside the ", intensity_.name,
            " range chosen for this file; set XyzReaderOptions::intensity to read it"));
      }
      block->intensity.push_back(static_cast<float>((v[3] - intensity_.low) / span));
    }
    if (color) {
      for (int i = first_color; i < first_color + 3; ++i) {
        if (!(v[i] >= 0 && v[i] <= 255) || v[i] != std::floor(v[i])) {
          return Error(absl::StrCat("colour ", v[i], " is not a whole number in [0, 255]"));
        }
      }
      block->red.push_back(static_cast<uint8_t>(v[first_color]));
      block->green.push_back(static_cast<uint8_t>(v[first_color + 1]));
      block->blue.push_back(static_cast<uint8_t>(v[first_color + 2]));
    }
    block->x.push_back(v[0]);
    block->y.push_back(v[1]);
    block->z.push_back(v[2]);
    ++points_read_;
  }
  return block->size();
}

}  // namespace

absl::StatusOr<std::unique_ptr<PointReader>> OpenXyzReader(std::unique_ptr<ByteSource> source,
                                                           const XyzReaderOptions& options) {
  return std::make_unique<XyzReader>(std::move(source), options);
}

}  // namespace scanforge
