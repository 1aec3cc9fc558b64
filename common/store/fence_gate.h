#ifndef SCANFORGE_COMMON_STORE_FENCE_GATE_H_
#define SCANFORGE_COMMON_STORE_FENCE_GATE_H_

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "common/store/store.h"

namespace scanforge {

// Runs a write only while a lease is current, and keeps it current until the write is done.
// The job queue is the one implementation; the store depends only on this.
class FenceGate {
 public:
  virtual ~FenceGate() = default;
  // FAILED_PRECONDITION when `fence` is not the current lease of a running job.
  virtual absl::Status WithFence(const Fence& fence, absl::FunctionRef<absl::Status()> write) = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_STORE_FENCE_GATE_H_
