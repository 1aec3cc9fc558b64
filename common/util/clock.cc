#include "common/util/clock.h"

#include "absl/time/clock.h"

namespace scanforge {
namespace {

class RealClock : public Clock {
 public:
  int64_t NowMs() override { return absl::ToUnixMillis(absl::Now()); }
};

}  // namespace

Clock* Clock::Real() {
  static RealClock* clock = new RealClock();
  return clock;
}

}  // namespace scanforge
