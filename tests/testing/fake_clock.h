#ifndef SCANFORGE_TESTS_TESTING_FAKE_CLOCK_H_
#define SCANFORGE_TESTS_TESTING_FAKE_CLOCK_H_

#include <atomic>

#include "common/util/clock.h"

namespace scanforge {

// A clock tests move by hand.
class FakeClock : public Clock {
 public:
  explicit FakeClock(int64_t now_ms = 1'700'000'000'000) : now_ms_(now_ms) {}
  int64_t NowMs() override { return now_ms_.load(); }
  void Advance(int64_t ms) { now_ms_.fetch_add(ms); }

 private:
  std::atomic<int64_t> now_ms_;
};

}  // namespace scanforge

#endif  // SCANFORGE_TESTS_TESTING_FAKE_CLOCK_H_
