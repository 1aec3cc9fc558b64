#ifndef SCANFORGE_COMMON_UTIL_CSV_LINES_H_
#define SCANFORGE_COMMON_UTIL_CSV_LINES_H_

#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// The small CSV inputs people write by hand (station positions, origins): calls
// fn(line_number, fields) for every line of `text` that is neither blank nor a '#' comment, the
// line trimmed and split at ',', ';' or tabs. Line numbers count from 1 over every line. Stops at,
// and returns, the first error of fn.
absl::Status ForEachCsvLine(
    absl::string_view text,
    absl::FunctionRef<absl::Status(int line_number, const std::vector<absl::string_view>& fields)>
        fn);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_CSV_LINES_H_
