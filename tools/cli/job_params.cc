#include "tools/cli/job_params.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <memory>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "services/all_services.h"

namespace scanforge::cli {
namespace {

absl::Status JsonError(const std::string& what, const google::protobuf::util::Status& status) {
  return absl::InvalidArgumentError(
      absl::StrCat("--params: not ", what, ": ", std::string(status.message())));
}

}  // namespace

absl::StatusOr<google::protobuf::Any> ParamsFromJson(const std::string& kind,
                                                     const std::string& json) {
  // Read as free-form JSON first, to tell an Any (top-level "@type") from plain params.
  google::protobuf::Struct object;
  if (const auto status = google::protobuf::util::JsonStringToMessage(json, &object);
      !status.ok()) {
    return JsonError("a JSON object", status);
  }
  google::protobuf::Any any;
  if (object.fields().contains("@type")) {
    if (const auto status = google::protobuf::util::JsonStringToMessage(json, &any); !status.ok()) {
      return JsonError("a known \"@type\" with its fields", status);
    }
    return any;
  }
  const JobKind* known = AllServices().FindKind(kind);
  if (known == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--params: no params message known for kind '", kind, "' (known: ",
        absl::StrJoin(AllServices().kinds(), ", "), "); give its \"@type\" in the JSON"));
  }
  std::unique_ptr<google::protobuf::Message> params(
      google::protobuf::MessageFactory::generated_factory()->GetPrototype(known->params)->New());
  if (const auto status = google::protobuf::util::JsonStringToMessage(json, params.get());
      !status.ok()) {
    return JsonError(known->params->full_name(), status);
  }
  any.PackFrom(*params);
  return any;
}

}  // namespace scanforge::cli
