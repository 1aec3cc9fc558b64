#include "common/util/json.h"

#include <google/protobuf/util/json_util.h>

namespace scanforge {

std::string ToReportJson(const google::protobuf::Message& message) {
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  // Only fails for Any fields of unknown types, which reports do not have.
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  return json;
}

}  // namespace scanforge
