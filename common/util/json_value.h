#ifndef SCANFORGE_COMMON_UTIL_JSON_VALUE_H_
#define SCANFORGE_COMMON_UTIL_JSON_VALUE_H_

#include <google/protobuf/struct.pb.h>

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// Free-form JSON (exchange files with arrays of arrays, which no proto message maps) parsed into
// a google.protobuf.Value and read through typed accessors whose errors name the file and the
// JSON path of the offending value: "vehicle.json: parts[2].vertices[5]: expected 3 numbers".
class JsonValueRef {
 public:
  // Parses `json`; INVALID_ARGUMENT "<source>: ..." when it is not JSON.
  static absl::StatusOr<google::protobuf::Value> Parse(absl::string_view json,
                                                       absl::string_view source);

  // `value` must outlive the reference. `source` names the document in errors.
  JsonValueRef(const google::protobuf::Value& value, std::string source, std::string path = "")
      : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  bool IsNull() const;

  // A member of an object: required (INVALID_ARGUMENT when missing) or optional.
  absl::StatusOr<JsonValueRef> Field(absl::string_view key) const;
  std::optional<JsonValueRef> OptionalField(absl::string_view key) const;

  absl::StatusOr<std::string> String() const;
  // Field(key) read as a string or a number.
  absl::StatusOr<std::string> StringField(absl::string_view key) const;
  absl::StatusOr<double> NumberField(absl::string_view key) const;
  absl::StatusOr<double> Number() const;
  absl::StatusOr<std::vector<JsonValueRef>> Array() const;
  // An array of exactly `count` numbers ([x, y], [x, y, z]).
  absl::StatusOr<std::vector<double>> Numbers(size_t count) const;
  // An array whose elements are each an array of `count` numbers.
  absl::StatusOr<std::vector<std::vector<double>>> NumberTuples(size_t count) const;

  // INVALID_ARGUMENT "<source>: <path>: <message>".
  absl::Status Error(absl::string_view message) const;

 private:
  const google::protobuf::Value* value_;
  std::string source_;
  std::string path_;
};

// Builders for writing JSON documents of the same kind (see JsonValueToString).
google::protobuf::Value JsonNumber(double number);
google::protobuf::Value JsonString(absl::string_view text);
google::protobuf::Value JsonNull();
google::protobuf::Value JsonNumbers(const std::vector<double>& numbers);
// Compact (no whitespace) JSON of `value`.
std::string JsonValueToString(const google::protobuf::Value& value);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_JSON_VALUE_H_
