#ifndef SCANFORGE_GATEWAY_HTTP_SUBMIT_JSON_H_
#define SCANFORGE_GATEWAY_HTTP_SUBMIT_JSON_H_

#include <string>

#include "absl/status/statusor.h"
#include "scanforge/v1/jobs.pb.h"

namespace scanforge::http {

// A submission from the dashboard's JSON: SubmitJobRequest's fields, with "params" the kind's
// params as plain JSON (as `scanforge submit --params` takes them). The params are parsed and
// checked as the kind's handler will read them (services/job_params.h), so a bad value is
// refused now with its field named ("params.voxel_size: ...").
absl::StatusOr<v1::SubmitJobRequest> SubmitRequestFromJson(const std::string& json);

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_SUBMIT_JSON_H_
