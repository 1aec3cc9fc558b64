#ifndef SCANFORGE_GATEWAY_HTTP_HTTP_REPLY_H_
#define SCANFORGE_GATEWAY_HTTP_HTTP_REPLY_H_

#include <google/protobuf/message.h>
#include <httplib.h>

#include <string>

#include "absl/status/status.h"

namespace scanforge::http {

// The HTTP status of an absl::Status, as the gRPC edge maps the same codes: 400 invalid
// argument, 401 unauthenticated, 403 permission denied, 404 not found, 409 conflict
// (already exists, aborted, failed precondition), 413 resource exhausted, 422 data loss (a
// digest that does not match), 503 unavailable.
int HttpCodeOf(const absl::Status& status);

// Replies {"error": message, "code": "INVALID_ARGUMENT", "field": ...}; `field` is the leading
// "name:" of an INVALID_ARGUMENT message (our errors name the field that way), so a form can
// mark it.
void ReplyError(httplib::Response& response, const absl::Status& status);

// Replies a message as JSON with the proto field names, every field printed.
void ReplyMessage(httplib::Response& response, const google::protobuf::Message& message);
void ReplyJson(httplib::Response& response, const std::string& json, int code = 200);

// The request body read as JSON into `message`; INVALID_ARGUMENT naming the field otherwise.
absl::Status ParseBody(const httplib::Request& request, google::protobuf::Message* message);

// A message as compact JSON (proto field names, defaults printed).
std::string MessageJson(const google::protobuf::Message& message);

// `text` quoted as a JSON string.
std::string JsonQuote(const std::string& text);

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_HTTP_REPLY_H_
