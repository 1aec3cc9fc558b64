#include "common/formats/pcd/pcd_header.h"

#include <algorithm>
#include <charconv>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace scanforge::pcd {
namespace {

// Header lines are short; a longer one means the input is not PCD.
constexpr size_t kMaxHeaderLine = 64 << 10;
// A sanity bound on bytes per point (PCL's widest descriptors hold a few hundred floats).
constexpr uint64_t kMaxRecordSize = 1 << 20;

absl::Status LineError(const ByteSource& source, int64_t line, absl::string_view message) {
  return absl::InvalidArgumentError(absl::StrCat(source.name(), ": line ", line, ": ", message));
}

bool ParseUint(absl::string_view text, uint64_t* value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size();
}

bool ParseDouble(absl::string_view text) {
  double value;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

absl::StatusOr<Header> ReadHeader(ByteSource& source) {
  ByteStream stream(&source, kMaxHeaderLine);
  Header header;
  std::vector<std::string> names, sizes, types, counts;
  int64_t fields_line = 0, sizes_line = 0, types_line = 0, counts_line = 0, width_line = 0;
  int64_t points_line = 0;
  int64_t line_number = 0;
  absl::string_view line;
  while (true) {
    absl::StatusOr<bool> more = stream.ReadLine(&line);
    ++line_number;
    if (!more.ok()) return LineError(source, line_number, more.status().message());
    if (!*more) return LineError(source, line_number, "the input ends before the DATA line");
    std::vector<absl::string_view> words =
        absl::StrSplit(line, absl::ByAnyChar(" \t\r"), absl::SkipEmpty());
    if (words.empty() || words[0][0] == '#') continue;
    const absl::string_view key = words[0];
    const std::vector<absl::string_view> values(words.begin() + 1, words.end());
    auto keep = [&](std::vector<std::string>* out, int64_t* at) {
      out->clear();
      for (absl::string_view value : values) out->emplace_back(value);
      *at = line_number;
    };
    auto single = [&](uint64_t* value) -> absl::Status {
      if (values.size() != 1 || !ParseUint(values[0], value)) {
        return LineError(source, line_number, absl::StrCat("expected \"", key, " <count>\""));
      }
      return absl::OkStatus();
    };
    if (key == "VERSION") {
      if (values.size() != 1 || (values[0] != "0.7" && values[0] != ".7")) {
        return LineError(source, line_number, "only PCD version 0.7 is supported");
      }
    } else if (key == "FIELDS") {
      keep(&names, &fields_line);
    } else if (key == "SIZE") {
      keep(&sizes, &sizes_line);
    } else if (key == "TYPE") {
      keep(&types, &types_line);
    } else if (key == "COUNT") {
      keep(&counts, &counts_line);
    } else if (key == "WIDTH") {
      if (absl::Status s = single(&header.width); !s.ok()) return s;
      width_line = line_number;
    } else if (key == "HEIGHT") {
      if (absl::Status s = single(&header.height); !s.ok()) return s;
    } else if (key == "POINTS") {
      if (absl::Status s = single(&header.points); !s.ok()) return s;
      points_line = line_number;
    } else if (key == "VIEWPOINT") {
      // The acquisition viewpoint; the reader reports no pose or origin from it.
      if (values.size() != 7 || !std::all_of(values.begin(), values.end(), ParseDouble)) {
        return LineError(source, line_number, "expected VIEWPOINT tx ty tz qw qx qy qz");
      }
    } else if (key == "DATA") {
      if (values.size() == 1 && values[0] == "ascii") {
        header.data = Data::kAscii;
      } else if (values.size() == 1 && values[0] == "binary") {
        header.data = Data::kBinary;
      } else if (values.size() == 1 && values[0] == "binary_compressed") {
        header.data = Data::kBinaryCompressed;
      } else {
        return LineError(source, line_number, "expected DATA ascii, binary or binary_compressed");
      }
      break;
    } else {
      return LineError(source, line_number, absl::StrCat("unknown header keyword \"", key, "\""));
    }
  }
  header.data_offset = stream.offset();
  header.data_line = line_number + 1;

  if (names.empty()) return LineError(source, line_number, "no FIELDS before DATA");
  if (sizes.size() != names.size() || types.size() != names.size() ||
      (!counts.empty() && counts.size() != names.size())) {
    const int64_t at = sizes.size() != names.size()   ? sizes_line
                       : types.size() != names.size() ? types_line
                                                      : counts_line;
    return LineError(source, at == 0 ? line_number : at,
                     absl::StrCat("SIZE, TYPE and COUNT need one entry for each of the ",
                                  names.size(), " FIELDS"));
  }
  for (size_t f = 0; f < names.size(); ++f) {
    Field field;
    field.name = std::string(names[f]);
    uint64_t size = 0;
    if (!ParseUint(sizes[f], &size) || (size != 1 && size != 2 && size != 4 && size != 8)) {
      return LineError(
          source, sizes_line,
          absl::StrCat("field ", field.name, ": SIZE ", sizes[f], " is not 1, 2, 4 or 8"));
    }
    field.size = static_cast<int>(size);
    if (types[f].size() != 1 ||
        absl::string_view("IUF").find(types[f][0]) == absl::string_view::npos ||
        (types[f][0] == 'F' && size < 4)) {
      return LineError(source, types_line,
                       absl::StrCat("field ", field.name, ": TYPE ", types[f], " of SIZE ", size,
                                    " is not I, U or F (4 or 8 bytes)"));
    }
    field.type = types[f][0];
    if (!counts.empty() &&
        (!ParseUint(counts[f], &field.count) || field.count == 0 || field.count > kMaxRecordSize)) {
      return LineError(source, counts_line,
                       absl::StrCat("field ", field.name, ": COUNT ", counts[f], " is not usable"));
    }
    field.offset = header.record_size;
    header.record_size += field.count * size;
    if (header.record_size > kMaxRecordSize) {
      return LineError(source, fields_line,
                       absl::StrCat("points of more than ", kMaxRecordSize, " bytes"));
    }
    header.fields.push_back(std::move(field));
  }
  for (absl::string_view axis : {"x", "y", "z"}) {
    const auto it = std::find_if(header.fields.begin(), header.fields.end(),
                                 [&](const Field& f) { return f.name == axis; });
    if (it == header.fields.end() || it->count != 1) {
      return LineError(source, fields_line, absl::StrCat("no single-valued field ", axis));
    }
  }
  if (width_line == 0) return LineError(source, line_number, "no WIDTH before DATA");
  if (header.height != 0 && header.width > std::numeric_limits<uint64_t>::max() / header.height) {
    return LineError(source, width_line, "WIDTH * HEIGHT overflows");
  }
  const uint64_t grid = header.width * header.height;
  if (points_line == 0) {
    header.points = grid;
  } else if (header.points != grid) {
    return LineError(source, points_line,
                     absl::StrCat("POINTS ", header.points, " is not WIDTH * HEIGHT = ", grid));
  }
  return header;
}

}  // namespace scanforge::pcd
