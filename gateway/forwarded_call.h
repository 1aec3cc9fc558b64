#ifndef SCANFORGE_GATEWAY_FORWARDED_CALL_H_
#define SCANFORGE_GATEWAY_FORWARDED_CALL_H_

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>
#include <grpcpp/generic/async_generic_service.h>
#include <grpcpp/support/byte_buffer.h>
#include <grpcpp/support/client_callback.h>

#include <memory>

#include "absl/base/thread_annotations.h"
#include "absl/synchronization/mutex.h"

namespace scanforge {

// One call relayed as raw messages to the same method on `channel`: the client's messages
// upstream, the worker's downstream, then the worker's status. Unary and streaming calls alike
// travel as one bidirectional stream (on the wire they are the same). The client's deadline goes
// with the call and its cancellation cancels the worker's call. Deletes itself when done.
class ForwardedCall final : public grpc::ServerGenericBidiReactor {
 public:
  ForwardedCall(grpc::GenericCallbackServerContext* context,
                const std::shared_ptr<grpc::Channel>& channel);

  // The server side: a client message read, a worker message written to the client.
  void OnReadDone(bool ok) override;
  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override;

 private:
  // The client side, towards the worker.
  class Upstream final : public grpc::ClientBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer> {
   public:
    explicit Upstream(ForwardedCall* call) : call_(call) {}
    void OnWriteDone(bool ok) override;
    void OnReadDone(bool ok) override;
    void OnDone(const grpc::Status& status) override;

   private:
    ForwardedCall* const call_;
  };

  // Ends the upstream direction: no more client messages go to the worker. Releases the hold
  // that kept the worker's call open while they could.
  void StopForwarding();

  grpc::ClientContext upstream_context_;
  Upstream upstream_{this};
  grpc::ByteBuffer from_client_;
  grpc::ByteBuffer from_worker_;
  absl::Mutex mu_;
  // Client messages still go to the worker (the upstream hold is held).
  bool forwarding_ ABSL_GUARDED_BY(mu_) = true;
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_FORWARDED_CALL_H_
