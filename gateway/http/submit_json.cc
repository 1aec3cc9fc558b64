#include "gateway/http/submit_json.h"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include "absl/strings/str_cat.h"
#include "services/job_params.h"

namespace scanforge::http {

absl::StatusOr<v1::SubmitJobRequest> SubmitRequestFromJson(const std::string& json) {
  // The params come as the kind's plain JSON, as on the CLI (`submit --params`); the rest of
  // the body is SubmitJobRequest's fields.
  google::protobuf::Struct body;
  if (!google::protobuf::util::JsonStringToMessage(json.empty() ? "{}" : json, &body).ok()) {
    return absl::InvalidArgumentError("body: not a JSON object");
  }
  std::string params_json;
  if (auto params = body.fields().find("params"); params != body.fields().end()) {
    if (!google::protobuf::util::MessageToJsonString(params->second, &params_json).ok()) {
      return absl::InvalidArgumentError("params: not JSON");
    }
    body.mutable_fields()->erase("params");
  }
  std::string rest;
  if (!google::protobuf::util::MessageToJsonString(body, &rest).ok()) {
    return absl::InvalidArgumentError("body: not JSON");
  }
  v1::SubmitJobRequest submit;
  if (const auto status = google::protobuf::util::JsonStringToMessage(rest, &submit);
      !status.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("body: ", std::string(status.message())));
  }
  if (submit.kind().empty()) return absl::InvalidArgumentError("kind: required");
  if (!params_json.empty() && params_json != "{}") {
    absl::StatusOr<google::protobuf::Any> params =
        ParamsFromJson(submit.kind(), params_json, "params");
    if (!params.ok()) return params.status();
    *submit.mutable_params() = *std::move(params);
  }
  if (absl::Status s = CheckJobParams(submit.kind(), submit.params()); !s.ok()) return s;
  return submit;
}

}  // namespace scanforge::http
