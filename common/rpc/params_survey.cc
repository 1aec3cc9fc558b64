#include "common/rpc/params_survey.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <memory>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

struct UnpackedParams {
  std::unique_ptr<google::protobuf::Message> message;
  const google::protobuf::FieldDescriptor* survey_id;
};

absl::StatusOr<UnpackedParams> Unpack(const google::protobuf::Any& params) {
  std::string type_name;
  if (!google::protobuf::Any::ParseAnyTypeUrl(params.type_url(), &type_name)) {
    return absl::InvalidArgumentError(absl::StrCat("params: no type in '", params.type_url(), "'"));
  }
  const google::protobuf::Descriptor* type =
      google::protobuf::DescriptorPool::generated_pool()->FindMessageTypeByName(type_name);
  if (type == nullptr) return absl::NotFoundError(absl::StrCat("params: unknown type ", type_name));
  const google::protobuf::FieldDescriptor* field = type->FindFieldByName("survey_id");
  if (field == nullptr || field->type() != google::protobuf::FieldDescriptor::TYPE_STRING ||
      field->is_repeated()) {
    return absl::InvalidArgumentError(absl::StrCat("params: ", type_name, " has no survey_id"));
  }
  std::unique_ptr<google::protobuf::Message> message(
      google::protobuf::MessageFactory::generated_factory()->GetPrototype(type)->New());
  if (!params.UnpackTo(message.get())) {
    return absl::InvalidArgumentError(absl::StrCat("params: not a valid ", type_name));
  }
  return UnpackedParams{std::move(message), field};
}

}  // namespace

absl::StatusOr<std::string> ParamsSurveyId(const google::protobuf::Any& params) {
  absl::StatusOr<UnpackedParams> unpacked = Unpack(params);
  if (!unpacked.ok()) return unpacked.status();
  return unpacked->message->GetReflection()->GetString(*unpacked->message, unpacked->survey_id);
}

absl::Status SetParamsSurveyId(google::protobuf::Any& params, const std::string& survey_id) {
  absl::StatusOr<UnpackedParams> unpacked = Unpack(params);
  if (!unpacked.ok()) return unpacked.status();
  unpacked->message->GetReflection()->SetString(unpacked->message.get(), unpacked->survey_id,
                                                survey_id);
  params.PackFrom(*unpacked->message);
  return absl::OkStatus();
}

}  // namespace scanforge
