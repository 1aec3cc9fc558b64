#ifndef SCANFORGE_SERVICES_JOB_PARAMS_H_
#define SCANFORGE_SERVICES_JOB_PARAMS_H_

#include <google/protobuf/any.pb.h>

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// The params of a job of `kind` from JSON. A JSON object with "@type" is taken as an Any of that
// type, for any message this binary knows; otherwise it is read as the params message of
// `kind`. INVALID_ARGUMENT, its message starting with `label` (the flag or field the JSON came
// in: "--params", "params"), for malformed JSON or a kind without a known params message.
absl::StatusOr<google::protobuf::Any> ParamsFromJson(const std::string& kind,
                                                     const std::string& json,
                                                     absl::string_view label = "--params");

// Checks `params` of a job of `kind` as the kind's handler will read them (JobKind::check_params),
// so a bad value is refused at submission naming its field ("<label>.voxel_size: ..."). OK for
// a kind this binary does not know (the gateway may queue kinds of newer workers) or without a
// check.
absl::Status CheckJobParams(const std::string& kind, const google::protobuf::Any& params,
                            absl::string_view label = "params");

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_JOB_PARAMS_H_
