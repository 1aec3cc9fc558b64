#include "services/ingest/origins.h"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <charconv>
#include <cmath>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/util/csv_lines.h"
#include "common/util/numbers.h"

namespace scanforge {
namespace {

absl::StatusOr<OriginTable> ParseJson(absl::string_view text, absl::string_view source) {
  google::protobuf::Struct object;
  if (!google::protobuf::util::JsonStringToMessage(std::string(text), &object).ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ": not a JSON object of name: [x, y, z]"));
  }
  OriginTable table;
  for (const auto& [name, value] : object.fields()) {
    const auto& list = value.list_value().values();
    if (list.size() != 3) {
      return absl::InvalidArgumentError(
          absl::StrCat(source, ": station '", name, "': expected [x, y, z]"));
    }
    Eigen::Vector3d origin(list[0].number_value(), list[1].number_value(), list[2].number_value());
    if (!origin.allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat(source, ": station '", name, "': not finite"));
    }
    table[name] = origin;
  }
  return table;
}

}  // namespace

absl::StatusOr<OriginTable> ParseOrigins(absl::string_view text, absl::string_view source) {
  if (absl::StartsWith(absl::StripLeadingAsciiWhitespace(text), "{"))
    return ParseJson(text, source);
  OriginTable table;
  absl::Status status =
      ForEachCsvLine(text, [&](int line_number, const std::vector<absl::string_view>& fields) {
        double xyz[3];
        const bool numeric = fields.size() == 4 && ParseNumber(fields[1], &xyz[0]) &&
                             ParseNumber(fields[2], &xyz[1]) && ParseNumber(fields[3], &xyz[2]);
        if (!numeric) {
          if (line_number == 1 && table.empty()) return absl::OkStatus();  // a header line
          return absl::InvalidArgumentError(
              absl::StrCat(source, ":", line_number, ": expected 'name,x,y,z'"));
        }
        table[std::string(absl::StripAsciiWhitespace(fields[0]))] =
            Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
        return absl::OkStatus();
      });
  if (!status.ok()) return status;
  if (table.empty()) return absl::InvalidArgumentError(absl::StrCat(source, ": no stations"));
  return table;
}

}  // namespace scanforge
