#include "gateway/rpc_forwarder.h"

#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/strip.h"
#include "common/rpc/channel.h"
#include "common/rpc/status.h"
#include "gateway/forwarded_call.h"

namespace scanforge {
namespace {

// Answers a call with `status` alone.
class RefusedCall final : public grpc::ServerGenericBidiReactor {
 public:
  explicit RefusedCall(const grpc::Status& status) { Finish(status); }
  void OnDone() override { delete this; }
};

// "scanforge.v1.CollisionService" of "/scanforge.v1.CollisionService/CheckPath".
absl::string_view ServiceOf(absl::string_view method) {
  if (absl::ConsumePrefix(&method, "/")) method = method.substr(0, method.find('/'));
  return method;
}

}  // namespace

std::vector<ForwardedRpcService> ForwardedRpcServicesOf(
    const std::vector<const ServiceDefinition*>& services) {
  std::vector<ForwardedRpcService> forwarded;
  for (const ServiceDefinition* service : services) {
    if (!service->rpc_service) continue;
    ForwardedRpcService entry{.name = service->rpc_service_name, .kinds = {}};
    for (const JobKind& kind : service->kinds) entry.kinds.push_back(kind.kind);
    forwarded.push_back(std::move(entry));
  }
  return forwarded;
}

grpc::ServerGenericBidiReactor* RpcForwarder::CreateReactor(
    grpc::GenericCallbackServerContext* context) {
  const absl::string_view name = ServiceOf(context->method());
  const ForwardedRpcService* service = nullptr;
  for (const ForwardedRpcService& candidate : services_) {
    if (candidate.name == name) service = &candidate;
  }
  if (service == nullptr) {
    return new RefusedCall(grpc::Status(grpc::StatusCode::UNIMPLEMENTED,
                                        absl::StrCat("unknown method ", context->method())));
  }
  if (absl::Status s = auth_->Check(context, Role::kViewer); !s.ok()) {
    return new RefusedCall(ToGrpcStatus(s));
  }
  const std::vector<std::string> addresses = roster_->RpcAddresses(service->kinds);
  if (addresses.empty()) {
    const std::string kinds = absl::StrJoin(service->kinds, "', '");
    const bool served = std::any_of(service->kinds.begin(), service->kinds.end(),
                                    [&](const std::string& kind) { return roster_->Serves(kind); });
    return new RefusedCall(
        grpc::Status(grpc::StatusCode::UNAVAILABLE,
                     absl::StrCat("no worker answers ", service->name, ": ",
                                  served ? absl::StrCat("the workers serving '", kinds,
                                                        "' were started without --rpc_listen")
                                         : absl::StrCat("no live worker serves '", kinds, "'"))));
  }
  std::string address;
  {
    absl::MutexLock lock(&mu_);
    address = addresses[next_++ % addresses.size()];
  }
  return new ForwardedCall(context, ChannelTo(address));
}

std::shared_ptr<grpc::Channel> RpcForwarder::ChannelTo(const std::string& address) {
  absl::MutexLock lock(&mu_);
  std::shared_ptr<grpc::Channel>& channel = channels_[address];
  if (channel == nullptr) {
    grpc::ChannelArguments arguments;
    arguments.SetMaxReceiveMessageSize(kMaxMessageBytes);
    arguments.SetMaxSendMessageSize(kMaxMessageBytes);
    channel = grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), arguments);
  }
  return channel;
}

}  // namespace scanforge
