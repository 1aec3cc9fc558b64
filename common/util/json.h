#ifndef SCANFORGE_COMMON_UTIL_JSON_H_
#define SCANFORGE_COMMON_UTIL_JSON_H_

#include <google/protobuf/message.h>

#include <string>

namespace scanforge {

// A report message as the JSON deliverable people read: indented, proto field names, every
// field printed even at its default.
std::string ToReportJson(const google::protobuf::Message& message);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_JSON_H_
