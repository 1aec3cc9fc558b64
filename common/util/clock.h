#ifndef SCANFORGE_COMMON_UTIL_CLOCK_H_
#define SCANFORGE_COMMON_UTIL_CLOCK_H_

#include <cstdint>

namespace scanforge {

// Wall-clock milliseconds since the Unix epoch. An interface so that the job queue's leases and
// backoffs can be tested without sleeping.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual int64_t NowMs() = 0;

  // The process-wide real clock.
  static Clock* Real();
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_CLOCK_H_
