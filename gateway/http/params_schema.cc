#include "gateway/http/params_schema.h"

#include <google/protobuf/descriptor.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "gateway/http/http_reply.h"
#include "scanforge/v1/options.pb.h"

namespace scanforge::http {
namespace {

using google::protobuf::FieldDescriptor;

std::string TypeOf(const FieldDescriptor& field) {
  switch (field.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
    case FieldDescriptor::CPPTYPE_FLOAT:
      return "number";
    case FieldDescriptor::CPPTYPE_INT32:
    case FieldDescriptor::CPPTYPE_INT64:
    case FieldDescriptor::CPPTYPE_UINT32:
    case FieldDescriptor::CPPTYPE_UINT64:
      return "integer";
    case FieldDescriptor::CPPTYPE_BOOL:
      return "boolean";
    case FieldDescriptor::CPPTYPE_ENUM:
      return "enum";
    case FieldDescriptor::CPPTYPE_STRING:
      return field.type() == FieldDescriptor::TYPE_BYTES ? "bytes" : "string";
    case FieldDescriptor::CPPTYPE_MESSAGE:
      return "object";
  }
  return "string";
}

std::string FieldJson(const FieldDescriptor& field) {
  const v1::ParamSpec& spec = field.options().GetExtension(v1::param);
  std::string json = absl::StrCat(
      "{\"name\": ", JsonQuote(field.name()), ", \"type\": ", JsonQuote(TypeOf(field)),
      ", \"repeated\": ", field.is_repeated() ? "true" : "false",
      ", \"default\": ", JsonQuote(spec.default_value()), ", \"unit\": ", JsonQuote(spec.unit()),
      ", \"doc\": ", JsonQuote(spec.doc()), ", \"hidden\": ", spec.hidden() ? "true" : "false",
      ", \"file\": ", spec.file() ? "true" : "false");
  if (field.enum_type() != nullptr) {
    std::vector<std::string> values;
    for (int i = 0; i < field.enum_type()->value_count(); ++i) {
      values.push_back(JsonQuote(field.enum_type()->value(i)->name()));
    }
    absl::StrAppend(&json, ", \"enum\": [", absl::StrJoin(values, ", "), "]");
  }
  return json + "}";
}

}  // namespace

std::string KindsSchemaJson(const ServiceRegistry& registry) {
  std::vector<std::string> kinds;
  for (const ServiceDefinition& service : registry.services()) {
    for (const JobKind& kind : service.kinds) {
      std::vector<std::string> fields;
      for (int i = 0; i < kind.params->field_count(); ++i) {
        fields.push_back(FieldJson(*kind.params->field(i)));
      }
      kinds.push_back(absl::StrCat("{\"kind\": ", JsonQuote(kind.kind),
                                   ", \"service\": ", JsonQuote(service.name),
                                   ", \"summary\": ", JsonQuote(service.summary),
                                   ", \"params_type\": ", JsonQuote(kind.params->full_name()),
                                   ", \"params\": [", absl::StrJoin(fields, ", "), "]}"));
    }
  }
  return absl::StrCat("{\"kinds\": [", absl::StrJoin(kinds, ",\n"), "]}");
}

}  // namespace scanforge::http
