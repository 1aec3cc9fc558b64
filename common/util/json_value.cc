#include "common/util/json_value.h"

#include <google/protobuf/util/json_util.h>

#include "absl/strings/str_cat.h"

namespace scanforge {

using google::protobuf::Value;

absl::StatusOr<Value> JsonValueRef::Parse(absl::string_view json, absl::string_view source) {
  Value value;
  const auto parsed = google::protobuf::util::JsonStringToMessage(std::string(json), &value);
  if (!parsed.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ": not valid JSON: ", std::string(parsed.message())));
  }
  return value;
}

bool JsonValueRef::IsNull() const { return value_->kind_case() == Value::kNullValue; }

absl::Status JsonValueRef::Error(absl::string_view message) const {
  return absl::InvalidArgumentError(
      absl::StrCat(source_, ": ", path_.empty() ? "(top level)" : path_, ": ", message));
}

std::optional<JsonValueRef> JsonValueRef::OptionalField(absl::string_view key) const {
  if (value_->kind_case() != Value::kStructValue) return std::nullopt;
  const auto& fields = value_->struct_value().fields();
  auto it = fields.find(std::string(key));
  if (it == fields.end()) return std::nullopt;
  return JsonValueRef(it->second, source_,
                      path_.empty() ? std::string(key) : absl::StrCat(path_, ".", key));
}

absl::StatusOr<JsonValueRef> JsonValueRef::Field(absl::string_view key) const {
  if (value_->kind_case() != Value::kStructValue) return Error("expected an object");
  std::optional<JsonValueRef> field = OptionalField(key);
  if (!field.has_value()) return Error(absl::StrCat("missing \"", key, "\""));
  return *field;
}

absl::StatusOr<std::string> JsonValueRef::String() const {
  if (value_->kind_case() != Value::kStringValue) return Error("expected a string");
  return value_->string_value();
}

absl::StatusOr<std::string> JsonValueRef::StringField(absl::string_view key) const {
  absl::StatusOr<JsonValueRef> field = Field(key);
  if (!field.ok()) return field.status();
  return field->String();
}

absl::StatusOr<double> JsonValueRef::NumberField(absl::string_view key) const {
  absl::StatusOr<JsonValueRef> field = Field(key);
  if (!field.ok()) return field.status();
  return field->Number();
}

absl::StatusOr<double> JsonValueRef::Number() const {
  if (value_->kind_case() != Value::kNumberValue) return Error("expected a number");
  return value_->number_value();
}

absl::StatusOr<std::vector<JsonValueRef>> JsonValueRef::Array() const {
  if (value_->kind_case() != Value::kListValue) return Error("expected an array");
  std::vector<JsonValueRef> elements;
  const auto& values = value_->list_value().values();
  elements.reserve(values.size());
  for (int i = 0; i < values.size(); ++i) {
    elements.emplace_back(values[i], source_, absl::StrCat(path_, "[", i, "]"));
  }
  return elements;
}

absl::StatusOr<std::vector<double>> JsonValueRef::Numbers(size_t count) const {
  const absl::Status wrong = Error(absl::StrCat("expected ", count, " numbers"));
  if (value_->kind_case() != Value::kListValue) return wrong;
  const auto& values = value_->list_value().values();
  if (static_cast<size_t>(values.size()) != count) return wrong;
  std::vector<double> numbers;
  for (const Value& v : values) {
    if (v.kind_case() != Value::kNumberValue) return wrong;
    numbers.push_back(v.number_value());
  }
  return numbers;
}

absl::StatusOr<std::vector<std::vector<double>>> JsonValueRef::NumberTuples(size_t count) const {
  absl::StatusOr<std::vector<JsonValueRef>> elements = Array();
  if (!elements.ok()) return elements.status();
  std::vector<std::vector<double>> tuples;
  tuples.reserve(elements->size());
  for (const JsonValueRef& element : *elements) {
    absl::StatusOr<std::vector<double>> tuple = element.Numbers(count);
    if (!tuple.ok()) return tuple.status();
    tuples.push_back(*std::move(tuple));
  }
  return tuples;
}

Value JsonNumber(double number) {
  Value v;
  v.set_number_value(number);
  return v;
}

Value JsonString(absl::string_view text) {
  Value v;
  v.set_string_value(std::string(text));
  return v;
}

Value JsonNull() {
  Value v;
  v.set_null_value(google::protobuf::NULL_VALUE);
  return v;
}

Value JsonNumbers(const std::vector<double>& numbers) {
  Value v;
  google::protobuf::ListValue* list = v.mutable_list_value();
  for (double n : numbers) *list->add_values() = JsonNumber(n);
  return v;
}

std::string JsonValueToString(const Value& value) {
  std::string json;
  // Only fails for non-finite numbers, which the writers never put in.
  (void)google::protobuf::util::MessageToJsonString(value, &json);
  return json;
}

}  // namespace scanforge
