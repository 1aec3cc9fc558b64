#include "gateway/forwarded_call.h"

#include <grpcpp/generic/generic_stub.h>

namespace scanforge {

// Holds on the upstream call keep it open while the server side may still start operations on
// it from its own reactions: one while client messages may come (released by StopForwarding),
// one while a worker message is being written to the client (its completion reads the next).
// So the worker's status reaches the client only after every message before it.
ForwardedCall::ForwardedCall(grpc::GenericCallbackServerContext* context,
                             const std::shared_ptr<grpc::Channel>& channel) {
  upstream_context_.set_deadline(context->deadline());
  grpc::GenericStub stub(channel);
  stub.PrepareBidiStreamingCall(&upstream_context_, context->method(), {}, &upstream_);
  upstream_.AddHold();
  upstream_.StartRead(&from_worker_);
  upstream_.StartCall();
  StartRead(&from_client_);
}

void ForwardedCall::OnReadDone(bool ok) {
  bool stop = false;
  {
    absl::MutexLock lock(&mu_);
    if (!forwarding_) return;
    if (ok) {
      upstream_.StartWrite(&from_client_);
    } else {
      // The client half-closed (or went away: OnCancel cancels the worker's call then).
      upstream_.StartWritesDone();
      stop = true;
    }
  }
  if (stop) StopForwarding();
}

void ForwardedCall::OnWriteDone(bool ok) {
  if (ok) {
    upstream_.StartRead(&from_worker_);
  } else {
    upstream_context_.TryCancel();  // the client is gone
  }
  upstream_.RemoveHold();
}

void ForwardedCall::OnCancel() { upstream_context_.TryCancel(); }

void ForwardedCall::OnDone() { delete this; }

void ForwardedCall::StopForwarding() {
  {
    absl::MutexLock lock(&mu_);
    if (!forwarding_) return;
    forwarding_ = false;
  }
  upstream_.RemoveHold();
}

void ForwardedCall::Upstream::OnWriteDone(bool ok) {
  {
    absl::MutexLock lock(&call_->mu_);
    if (!call_->forwarding_) return;
    if (ok) {
      call_->StartRead(&call_->from_client_);
      return;
    }
  }
  call_->StopForwarding();  // the worker's side broke; its status follows
}

void ForwardedCall::Upstream::OnReadDone(bool ok) {
  if (ok) {
    AddHold();
    call_->StartWrite(&call_->from_worker_);
  } else {
    // The worker ended the call: whatever the client still sends is not needed.
    call_->StopForwarding();
  }
}

void ForwardedCall::Upstream::OnDone(const grpc::Status& status) { call_->Finish(status); }

}  // namespace scanforge
