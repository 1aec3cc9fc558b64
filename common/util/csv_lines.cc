#include "common/util/csv_lines.h"

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_split.h"

namespace scanforge {

absl::Status ForEachCsvLine(
    absl::string_view text,
    absl::FunctionRef<absl::Status(int line_number, const std::vector<absl::string_view>& fields)>
        fn) {
  int line_number = 0;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    ++line_number;
    line = absl::StripAsciiWhitespace(line);
    if (line.empty() || absl::StartsWith(line, "#")) continue;
    const std::vector<absl::string_view> fields = absl::StrSplit(line, absl::ByAnyChar(",;\t"));
    if (absl::Status s = fn(line_number, fields); !s.ok()) return s;
  }
  return absl::OkStatus();
}

}  // namespace scanforge
