#include "gateway/http/http_reply.h"

#include <google/protobuf/util/json_util.h>

#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/string_view.h"

namespace scanforge::http {
namespace {

// The field an INVALID_ARGUMENT names first ("params.voxel_size: must be positive").
std::string FieldOf(const absl::Status& status) {
  if (status.code() != absl::StatusCode::kInvalidArgument) return "";
  const absl::string_view message = status.message();
  const size_t colon = message.find(':');
  if (colon == absl::string_view::npos || colon == 0) return "";
  const absl::string_view field = message.substr(0, colon);
  for (char c : field) {
    if (!absl::ascii_isalnum(c) && c != '_' && c != '.' && c != '[' && c != ']') return "";
  }
  return std::string(field);
}

}  // namespace

int HttpCodeOf(const absl::Status& status) {
  switch (status.code()) {
    case absl::StatusCode::kOk:
      return 200;
    case absl::StatusCode::kInvalidArgument:
    case absl::StatusCode::kOutOfRange:
      return 400;
    case absl::StatusCode::kUnauthenticated:
      return 401;
    case absl::StatusCode::kPermissionDenied:
      return 403;
    case absl::StatusCode::kNotFound:
      return 404;
    case absl::StatusCode::kAlreadyExists:
    case absl::StatusCode::kAborted:
    case absl::StatusCode::kFailedPrecondition:
      return 409;
    case absl::StatusCode::kResourceExhausted:
      return 413;
    // A digest that does not match what was declared: the upload, not the server, is at fault.
    case absl::StatusCode::kDataLoss:
      return 422;
    case absl::StatusCode::kUnavailable:
    case absl::StatusCode::kCancelled:
      return 503;
    default:
      return 500;
  }
}

std::string JsonQuote(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      default:
        if (c < 0x20) {
          out += absl::StrFormat("\\u%04x", c);
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

void ReplyError(httplib::Response& response, const absl::Status& status) {
  ReplyJson(response,
            absl::StrCat("{\"error\": ", JsonQuote(std::string(status.message())),
                         ", \"code\": ", JsonQuote(absl::StatusCodeToString(status.code())),
                         ", \"field\": ", JsonQuote(FieldOf(status)), "}"),
            HttpCodeOf(status));
}

std::string MessageJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string json;
  if (!google::protobuf::util::MessageToJsonString(message, &json, options).ok()) {
    // Only an Any of a type this binary does not know fails; say so rather than drop the reply.
    return "{\"error\": \"a field of this reply has a type unknown to the gateway\"}";
  }
  return json;
}

void ReplyMessage(httplib::Response& response, const google::protobuf::Message& message) {
  ReplyJson(response, MessageJson(message));
}

void ReplyJson(httplib::Response& response, const std::string& json, int code) {
  response.status = code;
  response.set_header("Cache-Control", "no-store");
  response.set_content(json, "application/json");
}

absl::Status ParseBody(const httplib::Request& request, google::protobuf::Message* message) {
  google::protobuf::util::JsonParseOptions options;
  const auto status = google::protobuf::util::JsonStringToMessage(
      request.body.empty() ? "{}" : request.body, message, options);
  if (status.ok()) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat("body: ", std::string(status.message())));
}

}  // namespace scanforge::http
