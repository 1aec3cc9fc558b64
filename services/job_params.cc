#include "services/job_params.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <memory>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "services/all_services.h"

namespace scanforge {
namespace {

absl::Status JsonError(absl::string_view label, const std::string& what,
                       const google::protobuf::util::Status& status) {
  return absl::InvalidArgumentError(
      absl::StrCat(label, ": not ", what, ": ", std::string(status.message())));
}

// protobuf names the field of a bad value in parentheses: "(voxel_size): invalid value ...".
// Said as "<label>.voxel_size: invalid value ..." it reads as our other field errors do.
absl::Status FieldError(absl::string_view label, const std::string& type,
                        const google::protobuf::util::Status& status) {
  const std::string text(status.message());
  const absl::string_view message = text;
  if (absl::StartsWith(message, "(")) {
    const size_t close = message.find("): ");
    if (close != absl::string_view::npos) {
      return absl::InvalidArgumentError(absl::StrCat(label, ".", message.substr(1, close - 1), ": ",
                                                     message.substr(close + 3), " (", type, ")"));
    }
  }
  return JsonError(label, type, status);
}

std::unique_ptr<google::protobuf::Message> NewParams(const JobKind& kind) {
  return std::unique_ptr<google::protobuf::Message>(
      google::protobuf::MessageFactory::generated_factory()->GetPrototype(kind.params)->New());
}

}  // namespace

absl::StatusOr<google::protobuf::Any> ParamsFromJson(const std::string& kind,
                                                     const std::string& json,
                                                     absl::string_view label) {
  // Read as free-form JSON first, to tell an Any (top-level "@type") from plain params.
  google::protobuf::Struct object;
  if (const auto status = google::protobuf::util::JsonStringToMessage(json, &object);
      !status.ok()) {
    return JsonError(label, "a JSON object", status);
  }
  google::protobuf::Any any;
  if (object.fields().contains("@type")) {
    if (const auto status = google::protobuf::util::JsonStringToMessage(json, &any); !status.ok()) {
      return JsonError(label, "a known \"@type\" with its fields", status);
    }
    return any;
  }
  const JobKind* known = AllServices().FindKind(kind);
  if (known == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(
        label, ": no params message known for kind '", kind, "' (known: ",
        absl::StrJoin(AllServices().kinds(), ", "), "); give its \"@type\" in the JSON"));
  }
  std::unique_ptr<google::protobuf::Message> params = NewParams(*known);
  if (const auto status = google::protobuf::util::JsonStringToMessage(json, params.get());
      !status.ok()) {
    return FieldError(label, known->params->full_name(), status);
  }
  any.PackFrom(*params);
  return any;
}

absl::Status CheckJobParams(const std::string& kind, const google::protobuf::Any& params,
                            absl::string_view label) {
  const JobKind* known = AllServices().FindKind(kind);
  if (known == nullptr) return absl::OkStatus();
  std::unique_ptr<google::protobuf::Message> message = NewParams(*known);
  if (!params.type_url().empty() && !params.UnpackTo(message.get())) {
    return absl::InvalidArgumentError(absl::StrCat(label, ": expected ", known->params->full_name(),
                                                   ", got ", params.type_url()));
  }
  if (known->check_params == nullptr) return absl::OkStatus();
  absl::Status status = known->check_params(*message);
  if (status.ok()) return status;
  return absl::Status(status.code(), absl::StrCat(label, ".", status.message()));
}

}  // namespace scanforge
