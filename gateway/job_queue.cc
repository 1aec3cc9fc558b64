#include "gateway/job_queue.h"

#include <algorithm>
#include <memory>
#include <string>

#include "absl/cleanup/cleanup.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/rpc/params_survey.h"
#include "common/store/proto_convert.h"
#include "common/util/ids.h"
#include "scanforge/v1/data.pb.h"

namespace scanforge {
namespace {

constexpr int kMaxAttemptsLimit = 100;
constexpr int kDefaultPageSize = 100;
constexpr int kMaxPageSize = 1000;
// A List call examines at most this many records, so a selective filter over a long history
// returns a short page and a token instead of one unbounded scan.
constexpr int kMaxExaminedPerPage = 100'000;
constexpr absl::Duration kMaxLeaseWait = absl::Seconds(30);

std::string SurveyResultKey(absl::string_view survey_id, absl::string_view job_id,
                            absl::string_view name) {
  return absl::StrCat("s/", survey_id, "/", job_id, "/", name);
}
std::string JobResultKey(absl::string_view job_id, absl::string_view name) {
  return absl::StrCat("j/", job_id, "/", name);
}

absl::Status StaleLease(absl::string_view job_id, uint64_t epoch) {
  return absl::FailedPreconditionError(absl::StrCat(
      "lease ", epoch, " of job ", job_id,
      " is not current (it expired, was granted again, or the job was cancelled or finished)"));
}

std::string KindList(const std::set<std::string>& kinds) {
  return kinds.empty() ? "none" : absl::StrJoin(kinds, ", ");
}

int64_t LivenessMs(const JobQueueOptions& options) {
  return options.worker_liveness_ms > 0 ? options.worker_liveness_ms : 3 * options.lease_ms;
}

}  // namespace

bool IsTerminal(v1::JobState state) {
  return state == v1::SUCCEEDED || state == v1::FAILED || state == v1::CANCELLED;
}

JobQueue::JobQueue(RocksDatabase* database, BlobStore* blobs, const JobQueueOptions& options,
                   Clock* clock)
    : database_(database),
      blobs_(blobs),
      options_(options),
      clock_(clock),
      hub_(options.watch_backlog),
      roster_(clock, LivenessMs(options)) {}

JobQueue::~JobQueue() { Shutdown(); }

absl::StatusOr<std::unique_ptr<JobQueue>> JobQueue::Open(RocksDatabase* database, BlobStore* blobs,
                                                         const JobQueueOptions& options,
                                                         Clock* clock) {
  std::unique_ptr<JobQueue> queue(new JobQueue(database, blobs, options, clock));
  if (absl::Status status = queue->Recover(); !status.ok()) return status;
  return queue;
}

absl::Status JobQueue::Recover() {
  // Drop the tombstones of finished jobs first; the scan below then reads live keys only.
  rocksdb::CompactRangeOptions compact;
  database_->db()
      ->CompactRange(compact, database_->handle(Column::kQueue), nullptr, nullptr)
      .PermitUncheckedError();
  std::vector<std::string> ids;
  absl::Status status =
      database_->Scan(Column::kQueue, "j", "k", [&ids](absl::string_view key, absl::string_view) {
        ids.emplace_back(key);
        return true;
      });
  if (!status.ok()) return status;

  absl::MutexLock lock(&mu_);
  const int64_t now = clock_->NowMs();
  for (const std::string& id : ids) {
    absl::StatusOr<std::optional<v1::Job>> job = LoadJob(id);
    if (!job.ok()) return job.status();
    if (!job->has_value()) {
      return absl::DataLossError(absl::StrCat("queue names job ", id, " but it has no record"));
    }
    ActiveJob& entry = active_[id];
    entry.job = **job;
    if (entry.job.state() == v1::RUNNING) {
      // The worker may still be at work and heartbeating; give it a whole lease to show it.
      entry.job.set_lease_deadline_ms(now + options_.lease_ms);
    }
  }
  std::vector<v1::Job> failures;
  for (auto& [id, entry] : active_) {
    for (const std::string& dep : entry.job.depends_on()) {
      auto it = active_.find(dep);
      if (it != active_.end()) {
        ++entry.pending_deps;
        it->second.dependents.push_back(id);
        continue;
      }
      absl::StatusOr<std::optional<v1::Job>> dep_job = LoadJob(dep);
      if (!dep_job.ok()) return dep_job.status();
      if (!dep_job->has_value() || (*dep_job)->state() != v1::SUCCEEDED) {
        v1::Job failed = entry.job;
        failed.set_state(v1::FAILED);
        failed.set_error(absl::StrCat("dependency ", dep, " did not succeed"));
        failed.set_finished_ms(now);
        failures.push_back(std::move(failed));
        break;
      }
    }
  }
  for (auto& [id, entry] : active_) Index(entry);
  if (failures.empty()) return absl::OkStatus();
  rocksdb::WriteBatch batch;
  std::vector<v1::Job> updates;
  for (const v1::Job& failed : failures) {
    updates.push_back(failed);
    FailDependents(failed.id(), absl::StrCat("dependency ", failed.id(), " failed"), &updates);
  }
  return Commit(std::move(updates), &batch);
}

absl::StatusOr<std::optional<v1::Job>> JobQueue::LoadJob(absl::string_view job_id) {
  absl::StatusOr<std::optional<std::string>> value = database_->Get(Column::kJobs, job_id);
  if (!value.ok()) return value.status();
  if (!value->has_value()) return std::nullopt;
  v1::Job job;
  if (!job.ParseFromString(**value)) {
    return absl::DataLossError(absl::StrCat("job ", job_id, ": corrupt record"));
  }
  return job;
}

int64_t JobQueue::Backoff(int attempt) const {
  int64_t wait = options_.backoff_initial_ms;
  for (int i = 1; i < attempt && wait < options_.backoff_max_ms; ++i) wait *= 2;
  return std::min(wait, options_.backoff_max_ms);
}

void JobQueue::Unindex(ActiveJob& entry) {
  const v1::Job& job = entry.job;
  auto ready = ready_.find(job.kind());
  if (ready != ready_.end()) ready->second.erase({-job.priority(), job.id()});
  delayed_.erase({job.not_before_ms(), job.id()});
  running_.erase({job.lease_deadline_ms(), job.id()});
}

void JobQueue::Index(ActiveJob& entry) {
  const v1::Job& job = entry.job;
  if (job.state() == v1::RUNNING) {
    running_.insert({job.lease_deadline_ms(), job.id()});
    if (entry.fence == nullptr || entry.fence->epoch != job.lease_epoch()) {
      entry.fence = std::make_shared<LeaseFence>(job.lease_epoch());
    }
    return;
  }
  if (entry.pending_deps > 0) return;  // woken by its last dependency
  if (job.not_before_ms() > clock_->NowMs()) {
    delayed_.insert({job.not_before_ms(), job.id()});
  } else {
    ready_[job.kind()].insert({-job.priority(), job.id()});
  }
  work_ready_.SignalAll();
}

void JobQueue::Apply(const v1::Job& job) {
  auto it = active_.find(job.id());
  if (it == active_.end()) {
    if (IsTerminal(job.state())) return;
    it = active_.emplace(job.id(), ActiveJob{}).first;
  }
  ActiveJob& entry = it->second;
  Unindex(entry);
  const bool lease_ends = entry.fence != nullptr &&
                          (job.state() != v1::RUNNING || job.lease_epoch() != entry.fence->epoch);
  if (lease_ends) {
    // Waits for fenced writes in flight under the old lease; later ones are refused.
    absl::MutexLock fence_lock(&entry.fence->mu);
    entry.fence->valid = false;
  }
  if (lease_ends) entry.fence.reset();
  entry.job = job;
  if (!IsTerminal(job.state())) {
    Index(entry);
    return;
  }
  std::vector<std::string> dependents = std::move(entry.dependents);
  active_.erase(it);
  if (job.state() != v1::SUCCEEDED) return;  // dependents were failed in the same commit
  for (const std::string& id : dependents) {
    auto dep = active_.find(id);
    if (dep == active_.end()) continue;
    Unindex(dep->second);
    --dep->second.pending_deps;
    Index(dep->second);
  }
}

void JobQueue::FailDependents(const std::string& job_id, const std::string& why,
                              std::vector<v1::Job>* updates) {
  auto it = active_.find(job_id);
  if (it == active_.end()) return;
  for (const std::string& id : it->second.dependents) {
    auto dep = active_.find(id);
    if (dep == active_.end() || IsTerminal(dep->second.job.state())) continue;
    v1::Job failed = dep->second.job;
    failed.set_state(v1::FAILED);
    failed.set_error(why);
    failed.set_finished_ms(clock_->NowMs());
    updates->push_back(failed);
    FailDependents(id, absl::StrCat("dependency ", id, " failed: ", why), updates);
  }
}

absl::Status JobQueue::Commit(std::vector<v1::Job> updates, rocksdb::WriteBatch* batch) {
  for (const v1::Job& job : updates) {
    batch->Put(database_->handle(Column::kJobs), job.id(), job.SerializeAsString());
    if (IsTerminal(job.state())) {
      // Each queue key is put once and deleted once, so a SingleDelete suffices and its
      // tombstone vanishes at the first compaction that meets the put.
      batch->SingleDelete(database_->handle(Column::kQueue), job.id());
    }
  }
  if (absl::Status status = database_->Write(batch); !status.ok()) return status;
  const int64_t now = clock_->NowMs();
  for (const v1::Job& job : updates) {
    Apply(job);
    hub_.Publish(Shown(job), now);
  }
  return absl::OkStatus();
}

v1::Job JobQueue::Shown(v1::Job job) const {
  if (job.state() == v1::QUEUED && !served_.contains(job.kind())) {
    job.set_waiting(absl::StrCat("no worker serves ", job.kind()));
  }
  return job;
}

absl::Status JobQueue::CheckServed(const v1::SubmitJobRequest& request) {
  if (request.queue_unserved() || roster_.Serves(request.kind())) return absl::OkStatus();
  constexpr absl::string_view kAnyway = "; submit with queue_unserved to queue it anyway";
  const std::vector<std::string>& known = options_.known_kinds;
  if (!known.empty() && std::find(known.begin(), known.end(), request.kind()) == known.end()) {
    // Kinds that live workers announce count as known too (a test worker's, a newer build's).
    std::set<std::string> listed(known.begin(), known.end());
    for (const std::string& served : roster_.ServedKinds()) listed.insert(served);
    return absl::InvalidArgumentError(absl::StrCat("unknown kind '", request.kind(),
                                                   "' (known: ", KindList(listed), ")", kAnyway));
  }
  return absl::FailedPreconditionError(
      absl::StrCat("no worker serves kind '", request.kind(),
                   "' (served now: ", KindList(roster_.ServedKinds()), ")", kAnyway));
}

void JobQueue::RefreshServed() {
  absl::MutexLock served_lock(&served_mu_);
  roster_.Prune();
  std::set<std::string> served = roster_.ServedKinds();
  std::set<std::string> changed;
  std::vector<std::pair<std::string, bool>> changes;
  {
    absl::MutexLock lock(&mu_);
    if (served == served_) return;
    for (const std::string& kind : served) {
      if (!served_.contains(kind)) changed.insert(kind);
    }
    for (const std::string& kind : served_) {
      if (!served.contains(kind)) changed.insert(kind);
    }
    served_ = std::move(served);
    // Jobs that start waiting are told at once. Jobs whose kind became served are not: a worker
    // leases them next, and that event clears `waiting`; telling every one of a large backlog
    // now would flood each Watch past its backlog limit the moment workers come up.
    const int64_t now = clock_->NowMs();
    for (const auto& [id, entry] : active_) {
      if (entry.job.state() == v1::QUEUED && changed.contains(entry.job.kind()) &&
          !served_.contains(entry.job.kind())) {
        hub_.Publish(Shown(entry.job), now);
      }
    }
    for (const std::string& kind : changed) changes.emplace_back(kind, served_.contains(kind));
  }
  if (listener_ == nullptr) return;
  for (const auto& [kind, served_now] : changes) listener_(kind, served_now);
}

void JobQueue::SetServedListener(ServedListener listener) {
  absl::MutexLock served_lock(&served_mu_);
  listener_ = std::move(listener);
  if (listener_ == nullptr) return;
  std::set<std::string> served;
  {
    absl::MutexLock lock(&mu_);
    served = served_;
  }
  for (const std::string& kind : options_.known_kinds) {
    if (!served.contains(kind)) listener_(kind, false);
  }
  for (const std::string& kind : served) listener_(kind, true);
}

absl::StatusOr<v1::SubmitJobResponse> JobQueue::Submit(const v1::SubmitJobRequest& request) {
  if (request.kind().empty()) return absl::InvalidArgumentError("kind: required");
  if (request.max_attempts() < 0 || request.max_attempts() > kMaxAttemptsLimit) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_attempts: must be 0 (default) to ", kMaxAttemptsLimit));
  }
  absl::MutexLock lock(&mu_);
  v1::SubmitJobResponse response;
  if (!request.idempotency_key().empty()) {
    absl::StatusOr<std::optional<std::string>> existing =
        database_->Get(Column::kIdempotency, request.idempotency_key());
    if (!existing.ok()) return existing.status();
    if (existing->has_value()) {
      auto it = active_.find(**existing);
      if (it != active_.end()) {
        *response.mutable_job() = Shown(it->second.job);
      } else {
        absl::StatusOr<std::optional<v1::Job>> job = LoadJob(**existing);
        if (!job.ok()) return job.status();
        if (!job->has_value()) return absl::DataLossError("idempotency key names a missing job");
        *response.mutable_job() = **job;
      }
      response.set_deduplicated(true);
      return response;
    }
  }
  if (absl::Status status = CheckServed(request); !status.ok()) return status;

  const int64_t now = clock_->NowMs();
  v1::Job job;
  job.set_id(NewSortableId("j", now));
  job.set_kind(request.kind());
  *job.mutable_params() = request.params();
  // A request without its own survey_id is filed under the one its params name (listings, and
  // the survey's results that the interactive services look up).
  job.set_survey_id(request.survey_id());
  if (job.survey_id().empty()) {
    absl::StatusOr<std::string> named = ParamsSurveyId(request.params());
    if (named.ok()) job.set_survey_id(*named);
  }
  *job.mutable_depends_on() = request.depends_on();
  job.set_idempotency_key(request.idempotency_key());
  job.set_priority(request.priority());
  job.set_max_attempts(request.max_attempts() > 0 ? request.max_attempts()
                                                  : options_.default_max_attempts);
  job.set_state(v1::QUEUED);
  job.set_created_ms(now);

  int pending = 0;
  for (const std::string& dep : request.depends_on()) {
    if (active_.contains(dep)) {
      ++pending;
      continue;
    }
    absl::StatusOr<std::optional<v1::Job>> dep_job = LoadJob(dep);
    if (!dep_job.ok()) return dep_job.status();
    if (!dep_job->has_value()) {
      return absl::NotFoundError(absl::StrCat("depends_on: no job ", dep));
    }
    if ((*dep_job)->state() != v1::SUCCEEDED) {
      job.set_state(v1::FAILED);
      job.set_error(
          absl::StrCat("dependency ", dep, " is ", v1::JobState_Name((*dep_job)->state())));
      job.set_finished_ms(now);
    }
  }

  rocksdb::WriteBatch batch;
  if (!IsTerminal(job.state())) batch.Put(database_->handle(Column::kQueue), job.id(), "");
  if (!job.idempotency_key().empty()) {
    batch.Put(database_->handle(Column::kIdempotency), job.idempotency_key(), job.id());
  }
  batch.Put(database_->handle(Column::kJobs), job.id(), job.SerializeAsString());
  if (absl::Status status = database_->Write(&batch); !status.ok()) return status;
  if (!IsTerminal(job.state())) {
    ActiveJob& entry = active_[job.id()];
    entry.job = job;
    entry.pending_deps = pending;
    for (const std::string& dep : job.depends_on()) {
      auto it = active_.find(dep);
      if (it != active_.end()) it->second.dependents.push_back(job.id());
    }
    Index(entry);
  }
  *response.mutable_job() = Shown(std::move(job));
  hub_.Publish(response.job(), now);
  return response;
}

absl::StatusOr<v1::Job> JobQueue::Get(absl::string_view job_id) {
  {
    absl::MutexLock lock(&mu_);
    auto it = active_.find(job_id);
    if (it != active_.end()) return Shown(it->second.job);
  }
  absl::StatusOr<std::optional<v1::Job>> job = LoadJob(job_id);
  if (!job.ok()) return job.status();
  if (!job->has_value()) return absl::NotFoundError(absl::StrCat("no job ", job_id));
  return **job;
}

absl::StatusOr<v1::ListJobsResponse> JobQueue::List(const v1::ListJobsRequest& request) {
  if (request.page_size() < 0 || request.page_size() > kMaxPageSize) {
    return absl::InvalidArgumentError(absl::StrCat("page_size: must be 0 to ", kMaxPageSize));
  }
  const int page_size = request.page_size() == 0 ? kDefaultPageSize : request.page_size();
  std::set<int> states(request.states().begin(), request.states().end());

  // Every job id starts with 'j'; the bounds keep the reverse scan inside them.
  rocksdb::ReadOptions read_options;
  rocksdb::Slice lower("j"), upper("k");
  read_options.iterate_lower_bound = &lower;
  read_options.iterate_upper_bound = &upper;
  std::unique_ptr<rocksdb::Iterator> it(
      database_->db()->NewIterator(read_options, database_->handle(Column::kJobs)));
  if (request.page_token().empty()) {
    it->SeekToLast();
  } else {
    it->SeekForPrev(request.page_token());
    if (it->Valid() && it->key() == rocksdb::Slice(request.page_token())) it->Prev();
  }
  v1::ListJobsResponse response;
  int examined = 0;
  for (; it->Valid(); it->Prev()) {
    if (response.jobs_size() == page_size || examined == kMaxExaminedPerPage) {
      response.set_next_page_token(response.jobs_size() > 0
                                       ? response.jobs(response.jobs_size() - 1).id()
                                       : it->key().ToString());
      break;
    }
    ++examined;
    v1::Job job;
    if (!job.ParseFromArray(it->value().data(), static_cast<int>(it->value().size()))) {
      return absl::DataLossError(absl::StrCat("job ", it->key().ToString(), ": corrupt record"));
    }
    if (!states.empty() && !states.contains(job.state())) continue;
    if (!request.kind().empty() && job.kind() != request.kind()) continue;
    if (!request.survey_id().empty() && job.survey_id() != request.survey_id()) continue;
    *response.add_jobs() = std::move(job);
  }
  if (absl::Status status = FromRocksStatus(it->status(), "listing jobs"); !status.ok()) {
    return status;
  }
  absl::MutexLock lock(&mu_);
  for (v1::Job& job : *response.mutable_jobs()) job = Shown(std::move(job));
  return response;
}

absl::StatusOr<v1::Job> JobQueue::Cancel(absl::string_view job_id) {
  absl::MutexLock lock(&mu_);
  auto it = active_.find(job_id);
  if (it == active_.end()) {
    absl::StatusOr<std::optional<v1::Job>> job = LoadJob(job_id);
    if (!job.ok()) return job.status();
    if (!job->has_value()) return absl::NotFoundError(absl::StrCat("no job ", job_id));
    return absl::FailedPreconditionError(
        absl::StrCat("job ", job_id, " already ", v1::JobState_Name((*job)->state())));
  }
  v1::Job cancelled = it->second.job;
  cancelled.set_state(v1::CANCELLED);
  cancelled.set_cancel_requested(true);
  cancelled.set_finished_ms(clock_->NowMs());
  std::vector<v1::Job> updates = {cancelled};
  FailDependents(cancelled.id(), absl::StrCat("dependency ", job_id, " was cancelled"), &updates);
  rocksdb::WriteBatch batch;
  if (absl::Status status = Commit(std::move(updates), &batch); !status.ok()) return status;
  return cancelled;
}

void JobQueue::PromoteDue(int64_t now) {
  while (!delayed_.empty() && delayed_.begin()->first <= now) {
    auto it = active_.find(delayed_.begin()->second);
    delayed_.erase(delayed_.begin());
    if (it != active_.end()) {
      ready_[it->second.job.kind()].insert({-it->second.job.priority(), it->second.job.id()});
    }
  }
}

absl::StatusOr<std::optional<v1::Job>> JobQueue::Lease(absl::string_view worker_id,
                                                       absl::Span<const std::string> kinds,
                                                       absl::Duration wait,
                                                       absl::string_view rpc_address) {
  if (worker_id.empty()) return absl::InvalidArgumentError("worker_id: required");
  if (kinds.empty()) return absl::InvalidArgumentError("kinds: at least one");
  const absl::Time give_up = absl::Now() + std::min(wait, kMaxLeaseWait);
  // The worker counts as live for the whole long poll, however long it waits.
  if (roster_.BeginLease(worker_id, kinds, rpc_address)) RefreshServed();
  absl::Cleanup end_lease = [this, worker_id] { roster_.EndLease(worker_id); };
  absl::MutexLock lock(&mu_);
  while (true) {
    if (shut_down_) return absl::UnavailableError("the gateway is shutting down");
    const int64_t now = clock_->NowMs();
    PromoteDue(now);
    const ReadyKey* best = nullptr;
    for (const std::string& kind : kinds) {
      auto it = ready_.find(kind);
      if (it == ready_.end() || it->second.empty()) continue;
      if (best == nullptr || *it->second.begin() < *best) best = &*it->second.begin();
    }
    if (best != nullptr) {
      v1::Job job = active_.at(best->second).job;
      job.set_state(v1::RUNNING);
      job.set_attempt(job.attempt() + 1);
      job.set_lease_epoch(job.lease_epoch() + 1);
      job.set_worker_id(std::string(worker_id));
      job.set_started_ms(now);
      job.set_lease_deadline_ms(now + options_.lease_ms);
      job.set_not_before_ms(0);
      job.clear_progress();
      rocksdb::WriteBatch batch;
      if (absl::Status status = Commit({job}, &batch); !status.ok()) return status;
      return job;
    }
    absl::Time wake = give_up;
    if (!delayed_.empty()) {
      wake = std::min(wake, absl::FromUnixMillis(delayed_.begin()->first));
    }
    if (absl::Now() >= give_up) return std::nullopt;
    work_ready_.WaitWithDeadline(&mu_, wake);
  }
}

absl::StatusOr<JobQueue::ActiveJob*> JobQueue::CurrentLease(absl::string_view job_id,
                                                            uint64_t epoch) {
  auto it = active_.find(job_id);
  if (it == active_.end() || it->second.job.state() != v1::RUNNING ||
      it->second.job.lease_epoch() != epoch) {
    return StaleLease(job_id, epoch);
  }
  return &it->second;
}

absl::StatusOr<v1::HeartbeatResponse> JobQueue::Heartbeat(const v1::HeartbeatRequest& request) {
  std::string worker_id = request.worker_id();
  std::string kind;
  absl::StatusOr<v1::HeartbeatResponse> response = ExtendLease(request, &worker_id, &kind);
  if (!worker_id.empty() && roster_.Touch(worker_id, kind, request.rpc_address())) {
    RefreshServed();
  }
  return response;
}

absl::StatusOr<v1::HeartbeatResponse> JobQueue::ExtendLease(const v1::HeartbeatRequest& request,
                                                            std::string* worker_id,
                                                            std::string* kind) {
  absl::MutexLock lock(&mu_);
  v1::HeartbeatResponse response;
  absl::StatusOr<ActiveJob*> entry = CurrentLease(request.job_id(), request.lease_epoch());
  if (!entry.ok()) {
    absl::StatusOr<std::optional<v1::Job>> job = LoadJob(request.job_id());
    if (!job.ok()) return job.status();
    const bool cancelled = job->has_value() && (*job)->state() == v1::CANCELLED &&
                           (*job)->lease_epoch() == request.lease_epoch();
    response.set_cancelled(cancelled);
    response.set_lease_lost(!cancelled);
    return response;
  }
  v1::Job job = (*entry)->job;
  // Workers older than HeartbeatRequest.worker_id still name themselves through their lease.
  if (worker_id->empty()) *worker_id = job.worker_id();
  *kind = job.kind();
  *job.mutable_progress() = request.progress();
  job.set_lease_deadline_ms(clock_->NowMs() + options_.lease_ms);
  rocksdb::WriteBatch batch;
  if (absl::Status status = Commit({job}, &batch); !status.ok()) return status;
  response.set_lease_deadline_ms(job.lease_deadline_ms());
  return response;
}

absl::Status JobQueue::Complete(const v1::CompleteRequest& request) {
  absl::MutexLock lock(&mu_);
  absl::StatusOr<ActiveJob*> entry = CurrentLease(request.job_id(), request.lease_epoch());
  if (!entry.ok()) return entry.status();
  v1::Job job = (*entry)->job;
  rocksdb::WriteBatch batch;
  rocksdb::ColumnFamilyHandle* results = database_->handle(Column::kResults);
  for (const v1::ResultRef& ref : request.results()) {
    absl::StatusOr<BlobInfo> info = blobs_->Info(ref.blob_id());
    if (!info.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("results: '", ref.name(), "' names blob ",
                                                     ref.blob_id(), " which does not exist"));
    }
    v1::ResultRef* stored = job.add_results();
    *stored = ref;
    stored->set_size_bytes(info->size_bytes);
    if (stored->media_type().empty()) stored->set_media_type(info->media_type);
    v1::SurveyResult record;
    record.set_job_id(job.id());
    record.set_kind(job.kind());
    record.set_name(stored->name());
    record.set_blob_id(stored->blob_id());
    record.set_media_type(stored->media_type());
    record.set_size_bytes(stored->size_bytes());
    const std::string value = record.SerializeAsString();
    batch.Put(results, JobResultKey(job.id(), ref.name()), value);
    if (!job.survey_id().empty()) {
      batch.Put(results, SurveyResultKey(job.survey_id(), job.id(), ref.name()), value);
    }
  }
  for (const v1::StoreWrite& write : request.writes()) {
    absl::StatusOr<Family> family = FromProto(write.family());
    if (!family.ok()) return family.status();
    rocksdb::ColumnFamilyHandle* handle = database_->handle(RocksDatabase::ColumnOf(*family));
    if (write.delete_()) {
      batch.Delete(handle, write.key());
    } else {
      batch.Put(handle, write.key(), write.value());
    }
  }
  job.set_state(v1::SUCCEEDED);
  job.mutable_progress()->set_fraction(1.0);
  job.set_finished_ms(clock_->NowMs());
  job.set_lease_deadline_ms(0);
  job.clear_error();
  return Commit({job}, &batch);
}

v1::Job JobQueue::AfterFailure(const v1::Job& current, const std::string& error, bool retryable,
                               bool release) {
  v1::Job job = current;
  job.set_lease_deadline_ms(0);
  if (release) {
    // The worker gave the job back unstarted in effect: this attempt does not count.
    job.set_state(v1::QUEUED);
    job.set_attempt(job.attempt() - 1);
    return job;
  }
  job.set_error(error);
  if (!retryable || job.attempt() >= job.max_attempts()) {
    job.set_state(v1::FAILED);
    job.set_finished_ms(clock_->NowMs());
    return job;
  }
  job.set_state(v1::QUEUED);
  job.set_not_before_ms(clock_->NowMs() + Backoff(job.attempt()));
  return job;
}

absl::Status JobQueue::Fail(const v1::FailRequest& request) {
  absl::MutexLock lock(&mu_);
  absl::StatusOr<ActiveJob*> entry = CurrentLease(request.job_id(), request.lease_epoch());
  if (!entry.ok()) return entry.status();
  v1::Job job =
      AfterFailure((*entry)->job, request.error(), request.retryable(), request.release());
  *job.mutable_error_detail() = request.error_detail();
  std::vector<v1::Job> updates = {job};
  if (job.state() == v1::FAILED) {
    FailDependents(job.id(), absl::StrCat("dependency ", job.id(), " failed: ", job.error()),
                   &updates);
  }
  rocksdb::WriteBatch batch;
  return Commit(std::move(updates), &batch);
}

absl::StatusOr<int> JobQueue::ExpireLeases() {
  RefreshServed();
  return ExpireRunningLeases();
}

absl::StatusOr<int> JobQueue::ExpireRunningLeases() {
  absl::MutexLock lock(&mu_);
  const int64_t now = clock_->NowMs();
  std::vector<v1::Job> updates;
  for (auto it = running_.begin(); it != running_.end() && it->first <= now; ++it) {
    const v1::Job& current = active_.at(it->second).job;
    v1::Job job = AfterFailure(current,
                               absl::StrCat("lease expired: worker ", current.worker_id(),
                                            " sent no heartbeat for ", options_.lease_ms, " ms"),
                               /*retryable=*/true, /*release=*/false);
    updates.push_back(job);
    if (job.state() == v1::FAILED) {
      FailDependents(job.id(), absl::StrCat("dependency ", job.id(), " failed: ", job.error()),
                     &updates);
    }
  }
  const int expired = static_cast<int>(updates.size());
  if (updates.empty()) return 0;
  rocksdb::WriteBatch batch;
  if (absl::Status status = Commit(std::move(updates), &batch); !status.ok()) return status;
  return expired;
}

absl::Status JobQueue::WithFence(const Fence& fence, absl::FunctionRef<absl::Status()> write) {
  std::shared_ptr<LeaseFence> lease;
  {
    absl::MutexLock lock(&mu_);
    absl::StatusOr<ActiveJob*> entry = CurrentLease(fence.job_id, fence.epoch);
    if (!entry.ok()) return entry.status();
    lease = (*entry)->fence;
  }
  absl::ReaderMutexLock lock(&lease->mu);
  if (!lease->valid) return StaleLease(fence.job_id, fence.epoch);
  return write();
}

std::unique_ptr<JobWatch> JobQueue::Watch(std::string job_id) {
  return hub_.Subscribe(std::move(job_id));
}

void JobQueue::Shutdown() {
  {
    absl::MutexLock lock(&mu_);
    shut_down_ = true;
    work_ready_.SignalAll();
  }
  hub_.Shutdown();
}

size_t JobQueue::active_jobs() {
  absl::MutexLock lock(&mu_);
  return active_.size();
}

}  // namespace scanforge
