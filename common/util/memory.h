#ifndef SCANFORGE_COMMON_UTIL_MEMORY_H_
#define SCANFORGE_COMMON_UTIL_MEMORY_H_

#include <cstdint>

namespace scanforge {

// Hands the allocator's free pages back to the system. glibc keeps what a thread freed in that
// thread's arena for its next allocation; a pass over tiles of different sizes on several threads
// then holds each arena's largest tile long after it is gone, and the process's resident memory
// grows with the densest tiles it has seen instead of with what it holds. Called between units of
// work that free all they allocated (a tile, a phase); a no-op where the allocator has no such
// call.
void ReleaseFreeMemory();

// The process's peak resident memory so far, bytes (getrusage); 0 where unknown. Reports read it
// after each phase of a job.
int64_t PeakResidentBytes();

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_MEMORY_H_
