#include "common/formats/ply/ply_header.h"

#include <charconv>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace scanforge::ply {
namespace {

// Header lines are short; a longer one means the input is not PLY.
constexpr size_t kMaxHeaderLine = 64 << 10;

absl::Status LineError(const ByteSource& source, int64_t line, absl::string_view message) {
  return absl::InvalidArgumentError(absl::StrCat(source.name(), ": line ", line, ": ", message));
}

bool ParseCount(absl::string_view text, uint64_t* count) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *count);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

int SizeOf(Type type) {
  switch (type) {
    case Type::kInt8:
    case Type::kUint8:
      return 1;
    case Type::kInt16:
    case Type::kUint16:
      return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32:
      return 4;
    case Type::kFloat64:
      return 8;
  }
  return 0;
}

std::optional<Type> ParseType(absl::string_view name) {
  static constexpr struct {
    absl::string_view name;
    Type type;
  } kNames[] = {
      {"char", Type::kInt8},       {"int8", Type::kInt8},       {"uchar", Type::kUint8},
      {"uint8", Type::kUint8},     {"short", Type::kInt16},     {"int16", Type::kInt16},
      {"ushort", Type::kUint16},   {"uint16", Type::kUint16},   {"int", Type::kInt32},
      {"int32", Type::kInt32},     {"uint", Type::kUint32},     {"uint32", Type::kUint32},
      {"float", Type::kFloat32},   {"float32", Type::kFloat32}, {"double", Type::kFloat64},
      {"float64", Type::kFloat64},
  };
  for (const auto& entry : kNames) {
    if (entry.name == name) return entry.type;
  }
  return std::nullopt;
}

std::optional<uint64_t> Element::FixedSize() const {
  uint64_t size = 0;
  for (const Property& property : properties) {
    if (property.count_type.has_value()) return std::nullopt;
    size += SizeOf(property.type);
  }
  return size;
}

absl::StatusOr<Header> ReadHeader(ByteSource& source) {
  ByteStream stream(&source, kMaxHeaderLine);
  Header header;
  bool have_format = false;
  int64_t line_number = 0;
  absl::string_view line;
  while (true) {
    absl::StatusOr<bool> more = stream.ReadLine(&line);
    ++line_number;
    if (!more.ok()) return LineError(source, line_number, more.status().message());
    if (!*more) return LineError(source, line_number, "the input ends before end_header");
    const std::vector<absl::string_view> words =
        absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    if (line_number == 1) {
      if (words.size() != 1 || words[0] != "ply") {
        return LineError(source, 1, "not a PLY file: the first line is not \"ply\"");
      }
      continue;
    }
    if (words.empty()) continue;
    const absl::string_view keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") break;
    if (keyword == "format") {
      if (words.size() != 3 || words[2] != "1.0") {
        return LineError(source, line_number, "expected \"format <encoding> 1.0\"");
      }
      if (words[1] == "ascii") {
        header.encoding = Encoding::kAscii;
      } else if (words[1] == "binary_little_endian") {
        header.encoding = Encoding::kBinaryLittleEndian;
      } else if (words[1] == "binary_big_endian") {
        header.encoding = Encoding::kBinaryBigEndian;
      } else {
        return LineError(source, line_number, absl::StrCat("unknown encoding \"", words[1], "\""));
      }
      have_format = true;
    } else if (keyword == "element") {
      Element element;
      if (words.size() != 3 || !ParseCount(words[2], &element.count)) {
        return LineError(source, line_number, "expected \"element <name> <count>\"");
      }
      element.name = std::string(words[1]);
      element.line = static_cast<int>(line_number);
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) {
        return LineError(source, line_number, "property before any element");
      }
      Property property;
      const bool list = words.size() == 5 && words[1] == "list";
      if (!list && words.size() != 3) {
        return LineError(source, line_number,
                         "expected \"property <type> <name>\" or "
                         "\"property list <count type> <item type> <name>\"");
      }
      const std::optional<Type> type = ParseType(words[list ? 3 : 1]);
      if (!type.has_value()) {
        return LineError(source, line_number,
                         absl::StrCat("unknown type \"", words[list ? 3 : 1], "\""));
      }
      property.type = *type;
      if (list) {
        property.count_type = ParseType(words[2]);
        if (!property.count_type.has_value() || *property.count_type == Type::kFloat32 ||
            *property.count_type == Type::kFloat64) {
          return LineError(
              source, line_number,
              absl::StrCat("list count type \"", words[2], "\" is not an integer type"));
        }
      }
      property.name = std::string(words.back());
      header.elements.back().properties.push_back(std::move(property));
    } else {
      return LineError(source, line_number,
                       absl::StrCat("unknown header keyword \"", keyword, "\""));
    }
  }
  if (!have_format) return LineError(source, line_number, "no format line before end_header");
  header.data_offset = stream.offset();
  header.data_line = line_number + 1;
  return header;
}

}  // namespace scanforge::ply
