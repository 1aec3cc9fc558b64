#ifndef SCANFORGE_GATEWAY_WORKER_ROSTER_H_
#define SCANFORGE_GATEWAY_WORKER_ROSTER_H_

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "absl/types/span.h"
#include "common/util/clock.h"

namespace scanforge {

// The workers the gateway has heard from and the job kinds each announced, so that it can tell
// whether a kind is served at all. Workers never sign off: a worker is live while one of its
// lease calls is in flight or for `liveness_ms` after it was last seen (lease or heartbeat).
// Each worker slot ("w1/0", "w1/1") is an entry of its own. A worker may also announce the
// address where it answers its services' interactive calls (the gateway forwards them there).
// Thread-safe.
class WorkerRoster {
 public:
  WorkerRoster(Clock* clock, int64_t liveness_ms) : clock_(clock), liveness_ms_(liveness_ms) {}

  // A lease call of `worker_id` for `kinds` began; `rpc_address` is where it answers
  // interactive calls (empty: nowhere). Returns true when that may have changed the served kinds
  // (a new or returning worker, or other kinds than before).
  bool BeginLease(absl::string_view worker_id, absl::Span<const std::string> kinds,
                  absl::string_view rpc_address = {});
  // The lease call begun by BeginLease returned.
  void EndLease(absl::string_view worker_id);
  // A heartbeat of `worker_id`. A worker the roster does not know (the gateway restarted while
  // it ran a long job) is recorded as serving `job_kind`, the one kind it is known to serve.
  // Returns true like BeginLease. A non-empty `rpc_address` replaces the one recorded.
  bool Touch(absl::string_view worker_id, absl::string_view job_kind,
             absl::string_view rpc_address = {});

  // The kinds some live worker serves.
  std::set<std::string> ServedKinds();
  bool Serves(absl::string_view kind);
  // The distinct addresses (sorted) of the live workers that serve one of `kinds` and announced
  // where they answer interactive calls.
  std::vector<std::string> RpcAddresses(absl::Span<const std::string> kinds);
  // Drops the workers that are no longer live.
  void Prune();

 private:
  struct Entry {
    std::vector<std::string> kinds;
    std::string rpc_address;
    int64_t last_seen_ms = 0;
    int leases_in_flight = 0;
  };
  bool Live(const Entry& entry, int64_t now) const {
    return entry.leases_in_flight > 0 || now - entry.last_seen_ms <= liveness_ms_;
  }

  Clock* const clock_;
  const int64_t liveness_ms_;
  absl::Mutex mu_;
  absl::flat_hash_map<std::string, Entry> workers_ ABSL_GUARDED_BY(mu_);
};

}  // namespace scanforge

#endif  // SCANFORGE_GATEWAY_WORKER_ROSTER_H_
