#ifndef SCANFORGE_SERVICES_INGEST_BLOCK_QUEUE_H_
#define SCANFORGE_SERVICES_INGEST_BLOCK_QUEUE_H_

#include <deque>

#include "absl/status/status.h"
#include "absl/synchronization/mutex.h"
#include "common/points/point_block.h"

namespace scanforge {

// A bounded hand-off of point blocks from a reading thread to a tiling thread: memory stays at
// `capacity` blocks however fast either side is. Either side may end it with a status.
class BlockQueue {
 public:
  explicit BlockQueue(size_t capacity) : capacity_(capacity) {}

  // Blocks while full; false once the queue was closed (stop producing).
  bool Push(PointBlock block) {
    absl::MutexLock lock(&mu_);
    auto room = [this]() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) {
      return closed_ || blocks_.size() < capacity_;
    };
    mu_.Await(absl::Condition(&room));
    if (closed_) return false;
    blocks_.push_back(std::move(block));
    return true;
  }
  // Blocks while empty; false at the end (see status()).
  bool Pop(PointBlock* block) {
    absl::MutexLock lock(&mu_);
    auto ready = [this]()
                     ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) { return closed_ || !blocks_.empty(); };
    mu_.Await(absl::Condition(&ready));
    if (blocks_.empty() || !status_.ok()) return false;
    *block = std::move(blocks_.front());
    blocks_.pop_front();
    return true;
  }
  // Ends the queue: OK from the producer at the end of its input, an error from either side.
  void Close(absl::Status status) {
    absl::MutexLock lock(&mu_);
    if (!closed_) status_ = std::move(status);
    closed_ = true;
  }
  absl::Status status() {
    absl::MutexLock lock(&mu_);
    return status_;
  }

 private:
  const size_t capacity_;
  absl::Mutex mu_;
  std::deque<PointBlock> blocks_ ABSL_GUARDED_BY(mu_);
  bool closed_ ABSL_GUARDED_BY(mu_) = false;
  absl::Status status_ ABSL_GUARDED_BY(mu_);
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_BLOCK_QUEUE_H_
