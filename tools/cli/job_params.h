#ifndef SCANFORGE_TOOLS_CLI_JOB_PARAMS_H_
#define SCANFORGE_TOOLS_CLI_JOB_PARAMS_H_

#include <google/protobuf/any.pb.h>

#include <string>

#include "absl/status/statusor.h"

namespace scanforge::cli {

// The params of a job of `kind` from JSON. A JSON object with "@type" is taken as an Any of that
// type, for any message this binary knows; otherwise it is read as the params message of
// `kind`. INVALID_ARGUMENT for malformed JSON or a kind without a known params message.
absl::StatusOr<google::protobuf::Any> ParamsFromJson(const std::string& kind,
                                                     const std::string& json);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_JOB_PARAMS_H_
