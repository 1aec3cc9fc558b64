#include "services/scanplan/placement_evaluation.h"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <algorithm>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/util/csv_lines.h"
#include "common/util/numbers.h"

namespace scanforge {
namespace {

using google::protobuf::Value;

absl::StatusOr<ManualStation> StationFromJson(const Value& v, int index) {
  const std::string where = absl::StrCat("stations.json: station ", index + 1);
  ManualStation s{index + 1, 0, 0};
  if (v.has_list_value()) {
    const auto& l = v.list_value();
    if (l.values_size() != 2 || !l.values(0).has_number_value() ||
        !l.values(1).has_number_value()) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": expected [x, y]"));
    }
    s.x = l.values(0).number_value();
    s.y = l.values(1).number_value();
    return s;
  }
  if (!v.has_struct_value()) {
    return absl::InvalidArgumentError(absl::StrCat(where, ": expected {\"x\": .., \"y\": ..}"));
  }
  const auto& fields = v.struct_value().fields();
  for (const auto& [key, out] : {std::pair<const char*, double*>{"x", &s.x}, {"y", &s.y}}) {
    const auto it = fields.find(key);
    if (it == fields.end() || !it->second.has_number_value()) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": \"", key, "\" must be a number"));
    }
    *out = it->second.number_value();
  }
  if (const auto it = fields.find("order"); it != fields.end()) {
    if (!it->second.has_number_value()) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": \"order\" must be a number"));
    }
    s.order = static_cast<int>(it->second.number_value());
  }
  return s;
}

absl::StatusOr<std::vector<ManualStation>> ParseJson(absl::string_view text) {
  Value root;
  if (!google::protobuf::util::JsonStringToMessage(std::string(text), &root).ok()) {
    return absl::InvalidArgumentError("stations.json: not valid JSON");
  }
  const Value* list = &root;
  if (root.has_struct_value()) {
    const auto it = root.struct_value().fields().find("stations");
    if (it == root.struct_value().fields().end()) {
      return absl::InvalidArgumentError("stations.json: no \"stations\" array");
    }
    list = &it->second;
  }
  if (!list->has_list_value()) {
    return absl::InvalidArgumentError("stations.json: \"stations\" must be an array");
  }
  std::vector<ManualStation> out;
  for (int i = 0; i < list->list_value().values_size(); ++i) {
    absl::StatusOr<ManualStation> s = StationFromJson(list->list_value().values(i), i);
    if (!s.ok()) return s.status();
    out.push_back(*s);
  }
  return out;
}

absl::StatusOr<std::vector<ManualStation>> ParseCsv(absl::string_view text) {
  std::vector<ManualStation> out;
  absl::Status status =
      ForEachCsvLine(text, [&](int line_number, const std::vector<absl::string_view>& fields) {
        std::vector<double> values(fields.size());
        bool numbers = true;
        for (size_t i = 0; i < fields.size(); ++i)
          numbers = numbers && ParseNumber(fields[i], &values[i]);
        if (!numbers) {
          if (out.empty() && line_number == 1) return absl::OkStatus();  // a header
          return absl::InvalidArgumentError(
              absl::StrCat("stations.csv: line ", line_number, ": expected numbers"));
        }
        if (values.size() == 2) {
          out.push_back({static_cast<int>(out.size()) + 1, values[0], values[1]});
        } else if (values.size() == 3) {
          out.push_back({static_cast<int>(values[0]), values[1], values[2]});
        } else {
          return absl::InvalidArgumentError(absl::StrCat("stations.csv: line ", line_number,
                                                         ": expected x,y or order,x,y, got ",
                                                         values.size(), " fields"));
        }
        return absl::OkStatus();
      });
  if (!status.ok()) return status;
  return out;
}

}  // namespace

absl::StatusOr<std::vector<ManualStation>> ParseStations(absl::string_view name,
                                                         absl::string_view bytes) {
  const std::string lower = absl::AsciiStrToLower(name);
  const bool json = absl::EndsWith(lower, ".json") ||
                    (!absl::EndsWith(lower, ".csv") &&
                     (absl::StartsWith(absl::StripLeadingAsciiWhitespace(bytes), "{") ||
                      absl::StartsWith(absl::StripLeadingAsciiWhitespace(bytes), "[")));
  absl::StatusOr<std::vector<ManualStation>> stations = json ? ParseJson(bytes) : ParseCsv(bytes);
  if (!stations.ok()) return stations.status();
  if (stations->empty()) return absl::InvalidArgumentError("stations: the file lists no station");
  std::stable_sort(
      stations->begin(), stations->end(),
      [](const ManualStation& a, const ManualStation& b) { return a.order < b.order; });
  return stations;
}

std::string PositionProblem(const PlanGrid& grid, int64_t cell) {
  if (grid.Is(cell, kSolidCell)) return "inside a solid";
  if (!grid.Is(cell, kFloorCell)) return "off the floor";
  if (grid.Is(cell, kSegmentCell)) return "on a segment";
  if (!grid.Is(cell, kCandidateCell)) return "closer than one cell to a segment";
  return "";
}

}  // namespace scanforge
