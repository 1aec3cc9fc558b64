#ifndef SCANFORGE_TOOLS_SIMULATE_ORDERED_BLOCKS_H_
#define SCANFORGE_TOOLS_SIMULATE_ORDERED_BLOCKS_H_

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"

namespace scanforge::simulate {

// Runs produce(block, slot) for blocks 0 .. count-1 on `threads` threads and consume(block,
// slot) on the calling thread strictly in block order, so output is streamed in scan order
// while rays are cast in parallel. At most `slots` blocks are produced ahead of consumption;
// `slot` in [0, slots) names the caller's buffer for the block and is reused only after that
// block was consumed, so memory stays bounded by `slots` buffers. The first consume error stops
// production and is returned.
absl::Status RunOrdered(int count, int threads, int slots,
                        absl::FunctionRef<void(int block, int slot)> produce,
                        absl::FunctionRef<absl::Status(int block, int slot)> consume);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_ORDERED_BLOCKS_H_
