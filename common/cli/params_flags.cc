#include "common/cli/params_flags.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/reflection.h>

#include <cmath>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/util/file.h"
#include "common/util/numbers.h"
#include "scanforge/v1/options.pb.h"

namespace scanforge::cli {
namespace {

using google::protobuf::FieldDescriptor;

absl::Status NotA(absl::string_view value, absl::string_view want) {
  return absl::InvalidArgumentError(absl::StrCat("'", value, "' is not ", want));
}

absl::Status SetOne(google::protobuf::Message& message, const FieldDescriptor& field,
                    absl::string_view value) {
  const google::protobuf::Reflection& r = *message.GetReflection();
  const bool repeated = field.is_repeated();
  double number = 0;
  int64_t integer = 0;
  switch (field.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
    case FieldDescriptor::CPPTYPE_FLOAT:
      if (!ParseNumber(value, &number)) return NotA(value, "a number");
      if (field.cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE) {
        repeated ? r.AddDouble(&message, &field, number) : r.SetDouble(&message, &field, number);
      } else {
        const float f = static_cast<float>(number);
        repeated ? r.AddFloat(&message, &field, f) : r.SetFloat(&message, &field, f);
      }
      return absl::OkStatus();
    case FieldDescriptor::CPPTYPE_INT32:
    case FieldDescriptor::CPPTYPE_INT64:
    case FieldDescriptor::CPPTYPE_UINT32:
    case FieldDescriptor::CPPTYPE_UINT64: {
      if (!ParseNumber(value, &integer)) return NotA(value, "an integer");
      const bool is_unsigned = field.cpp_type() == FieldDescriptor::CPPTYPE_UINT32 ||
                               field.cpp_type() == FieldDescriptor::CPPTYPE_UINT64;
      const bool is_32 = field.cpp_type() == FieldDescriptor::CPPTYPE_INT32 ||
                         field.cpp_type() == FieldDescriptor::CPPTYPE_UINT32;
      if (is_unsigned && integer < 0) return NotA(value, "0 or more");
      if (is_32 && (integer > (is_unsigned ? int64_t{UINT32_MAX} : int64_t{INT32_MAX}) ||
                    integer < INT32_MIN)) {
        return NotA(value, "a 32-bit integer");
      }
      switch (field.cpp_type()) {
        case FieldDescriptor::CPPTYPE_INT32:
          repeated ? r.AddInt32(&message, &field, static_cast<int32_t>(integer))
                   : r.SetInt32(&message, &field, static_cast<int32_t>(integer));
          break;
        case FieldDescriptor::CPPTYPE_INT64:
          repeated ? r.AddInt64(&message, &field, integer) : r.SetInt64(&message, &field, integer);
          break;
        case FieldDescriptor::CPPTYPE_UINT32:
          repeated ? r.AddUInt32(&message, &field, static_cast<uint32_t>(integer))
                   : r.SetUInt32(&message, &field, static_cast<uint32_t>(integer));
          break;
        default:
          repeated ? r.AddUInt64(&message, &field, static_cast<uint64_t>(integer))
                   : r.SetUInt64(&message, &field, static_cast<uint64_t>(integer));
      }
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_BOOL: {
      const std::string lower = absl::AsciiStrToLower(value);
      bool b;
      if (lower == "true" || lower == "1") {
        b = true;
      } else if (lower == "false" || lower == "0") {
        b = false;
      } else {
        return NotA(value, "true or false");
      }
      repeated ? r.AddBool(&message, &field, b) : r.SetBool(&message, &field, b);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_STRING:
      repeated ? r.AddString(&message, &field, std::string(value))
               : r.SetString(&message, &field, std::string(value));
      return absl::OkStatus();
    case FieldDescriptor::CPPTYPE_ENUM: {
      const google::protobuf::EnumValueDescriptor* e =
          field.enum_type()->FindValueByName(absl::AsciiStrToUpper(value));
      if (e == nullptr) return NotA(value, absl::StrCat("a ", field.enum_type()->name()));
      repeated ? r.AddEnum(&message, &field, e) : r.SetEnum(&message, &field, e);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_MESSAGE:
      break;
  }
  return absl::InvalidArgumentError("not settable from text");
}

const v1::ParamSpec* SpecOf(const FieldDescriptor& field) {
  if (!field.options().HasExtension(v1::param)) return nullptr;
  return &field.options().GetExtension(v1::param);
}

// SetFieldFromText without the field's name in the error, for callers that name it their way.
absl::Status SetValue(google::protobuf::Message& message, const FieldDescriptor& field,
                      absl::string_view value) {
  if (!field.is_repeated()) return SetOne(message, field, value);
  message.GetReflection()->ClearField(&message, &field);
  for (absl::string_view item : absl::StrSplit(value, ',', absl::SkipEmpty())) {
    if (absl::Status s = SetOne(message, field, absl::StripAsciiWhitespace(item)); !s.ok()) {
      return s;
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status SetFieldFromText(google::protobuf::Message& message, const FieldDescriptor& field,
                              absl::string_view value) {
  absl::Status s = SetValue(message, field, value);
  if (s.ok()) return s;
  return absl::InvalidArgumentError(absl::StrCat(field.name(), ": ", s.message()));
}

absl::Status ApplyDeclaredDefaults(google::protobuf::Message& params) {
  const google::protobuf::Descriptor& type = *params.GetDescriptor();
  for (int i = 0; i < type.field_count(); ++i) {
    const FieldDescriptor& field = *type.field(i);
    const v1::ParamSpec* spec = SpecOf(field);
    if (spec == nullptr || spec->default_value().empty()) continue;
    if (absl::Status s = SetFieldFromText(params, field, spec->default_value()); !s.ok()) {
      return absl::InternalError(
          absl::StrCat(type.full_name(), ": declared default of ", s.message()));
    }
  }
  return absl::OkStatus();
}

absl::Status BindParamsFlags(FlagSet& flags, google::protobuf::Message& params) {
  if (absl::Status s = ApplyDeclaredDefaults(params); !s.ok()) return s;
  const google::protobuf::Descriptor& type = *params.GetDescriptor();
  for (int i = 0; i < type.field_count(); ++i) {
    const FieldDescriptor* field = type.field(i);
    const v1::ParamSpec* spec = SpecOf(*field);
    if (spec == nullptr || spec->hidden()) continue;
    const std::string name = spec->flag().empty() ? field->name() : spec->flag();
    FlagSet::Custom flag;
    flag.is_bool = field->cpp_type() == FieldDescriptor::CPPTYPE_BOOL && !field->is_repeated();
    flag.default_text = spec->default_value();
    if (spec->file()) {
      flag.value_name = "FILE";
      flag.set = [&params, field, name](absl::string_view path) -> absl::Status {
        absl::StatusOr<std::string> text =
            ReadFileToString(std::string(path), absl::StrCat("--", name));
        if (!text.ok()) return text.status();
        absl::Status s = SetValue(params, *field, *text);
        if (!s.ok()) return absl::InvalidArgumentError(absl::StrCat("--", name, ": ", s.message()));
        return s;
      };
    } else {
      flag.value_name = spec->unit().empty() ? (field->is_repeated() ? "A,B" : "V") : spec->unit();
      flag.set = [&params, field, name](absl::string_view value) -> absl::Status {
        absl::Status s = SetValue(params, *field, value);
        if (!s.ok()) return absl::InvalidArgumentError(absl::StrCat("--", name, ": ", s.message()));
        return s;
      };
    }
    flags.Add(name, std::move(flag), spec->doc());
  }
  return absl::OkStatus();
}

}  // namespace scanforge::cli
