#include "gateway/worker_roster.h"

#include <algorithm>

namespace scanforge {

bool WorkerRoster::BeginLease(absl::string_view worker_id, absl::Span<const std::string> kinds,
                              absl::string_view rpc_address) {
  const int64_t now = clock_->NowMs();
  absl::MutexLock lock(&mu_);
  auto [it, added] = workers_.try_emplace(worker_id);
  Entry& entry = it->second;
  bool changed = added || !Live(entry, now);
  if (!std::equal(entry.kinds.begin(), entry.kinds.end(), kinds.begin(), kinds.end())) {
    entry.kinds.assign(kinds.begin(), kinds.end());
    changed = true;
  }
  entry.rpc_address = std::string(rpc_address);
  entry.last_seen_ms = now;
  ++entry.leases_in_flight;
  return changed;
}

void WorkerRoster::EndLease(absl::string_view worker_id) {
  const int64_t now = clock_->NowMs();
  absl::MutexLock lock(&mu_);
  auto it = workers_.find(worker_id);
  if (it == workers_.end()) return;
  --it->second.leases_in_flight;
  // The window starts when the call ends: a worker between two lease calls is still there.
  it->second.last_seen_ms = now;
}

bool WorkerRoster::Touch(absl::string_view worker_id, absl::string_view job_kind,
                         absl::string_view rpc_address) {
  const int64_t now = clock_->NowMs();
  absl::MutexLock lock(&mu_);
  auto it = workers_.find(worker_id);
  if (it == workers_.end()) {
    if (job_kind.empty()) return false;
    workers_[worker_id] = Entry{{std::string(job_kind)}, std::string(rpc_address), now, 0};
    return true;
  }
  const bool returning = !Live(it->second, now);
  it->second.last_seen_ms = now;
  if (!rpc_address.empty()) it->second.rpc_address = std::string(rpc_address);
  return returning;
}

std::set<std::string> WorkerRoster::ServedKinds() {
  const int64_t now = clock_->NowMs();
  absl::MutexLock lock(&mu_);
  std::set<std::string> served;
  for (const auto& [id, entry] : workers_) {
    if (Live(entry, now)) served.insert(entry.kinds.begin(), entry.kinds.end());
  }
  return served;
}

bool WorkerRoster::Serves(absl::string_view kind) {
  const int64_t now = clock_->NowMs();
  absl::MutexLock lock(&mu_);
  for (const auto& [id, entry] : workers_) {
    if (Live(entry, now) &&
        std::find(entry.kinds.begin(), entry.kinds.end(), kind) != entry.kinds.end()) {
      return true;
    }
  }
  return false;
}

std::vector<std::string> WorkerRoster::RpcAddresses(absl::Span<const std::string> kinds) {
  const int64_t now = clock_->NowMs();
  absl::MutexLock lock(&mu_);
  std::set<std::string> addresses;
  for (const auto& [id, entry] : workers_) {
    if (entry.rpc_address.empty() || !Live(entry, now)) continue;
    const bool serves = std::any_of(kinds.begin(), kinds.end(), [&](const std::string& kind) {
      return std::find(entry.kinds.begin(), entry.kinds.end(), kind) != entry.kinds.end();
    });
    if (serves) addresses.insert(entry.rpc_address);
  }
  return {addresses.begin(), addresses.end()};
}

void WorkerRoster::Prune() {
  const int64_t now = clock_->NowMs();
  absl::MutexLock lock(&mu_);
  absl::erase_if(workers_, [&](const auto& worker) { return !Live(worker.second, now); });
}

}  // namespace scanforge
