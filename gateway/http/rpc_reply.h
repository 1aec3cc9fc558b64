#ifndef SCANFORGE_GATEWAY_HTTP_RPC_REPLY_H_
#define SCANFORGE_GATEWAY_HTTP_RPC_REPLY_H_

#include <grpcpp/server_context.h>
#include <httplib.h>

#include "common/rpc/status.h"
#include "gateway/http/http_reply.h"

namespace scanforge::http {

// Calls the unary RPC `call(context, &reply)` of an in-process service implementation and
// replies its response, or its error, as JSON.
template <typename Reply, typename Call>
void ReplyRpc(httplib::Response& response, Call call) {
  grpc::ServerContext context;
  Reply reply;
  const grpc::Status status = call(&context, &reply);
  if (!status.ok()) return ReplyError(response, FromGrpcStatus(status));
  ReplyMessage(response, reply);
}

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_RPC_REPLY_H_
