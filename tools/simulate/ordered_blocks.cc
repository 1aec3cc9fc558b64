#include "tools/simulate/ordered_blocks.h"

#include <thread>
#include <vector>

#include "absl/synchronization/mutex.h"

namespace scanforge::simulate {

absl::Status RunOrdered(int count, int threads, int slots,
                        absl::FunctionRef<void(int block, int slot)> produce,
                        absl::FunctionRef<absl::Status(int block, int slot)> consume) {
  absl::Mutex mu;
  int next = 0;      // next block to produce
  int consumed = 0;  // blocks consumed so far
  bool stop = false;
  std::vector<bool> ready(slots, false);

  const auto worker = [&] {
    while (true) {
      int block;
      {
        absl::MutexLock lock(&mu);
        const auto can_take = [&] { return stop || next >= count || next < consumed + slots; };
        mu.Await(absl::Condition(&can_take));
        if (stop || next >= count) return;
        block = next++;
      }
      produce(block, block % slots);
      absl::MutexLock lock(&mu);
      ready[block % slots] = true;
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, threads); ++i) pool.emplace_back(worker);

  absl::Status status;
  for (int block = 0; block < count && status.ok(); ++block) {
    const int slot = block % slots;
    {
      absl::MutexLock lock(&mu);
      const auto is_ready = [&] { return static_cast<bool>(ready[slot]); };
      mu.Await(absl::Condition(&is_ready));
    }
    status = consume(block, slot);
    absl::MutexLock lock(&mu);
    ready[slot] = false;
    consumed = block + 1;
    if (!status.ok()) stop = true;
  }
  for (std::thread& thread : pool) thread.join();
  return status;
}

}  // namespace scanforge::simulate
