#ifndef SCANFORGE_COMMON_RPC_PARAMS_SURVEY_H_
#define SCANFORGE_COMMON_RPC_PARAMS_SURVEY_H_

#include <google/protobuf/any.pb.h>

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace scanforge {

// The survey a job's params name: the `survey_id` string field of the message packed in
// `params` (any type linked into this binary). NOT_FOUND for a type this binary does not know,
// INVALID_ARGUMENT for params that do not parse or a type without such a field.
absl::StatusOr<std::string> ParamsSurveyId(const google::protobuf::Any& params);

// Sets that field, with the same errors.
absl::Status SetParamsSurveyId(google::protobuf::Any& params, const std::string& survey_id);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RPC_PARAMS_SURVEY_H_
