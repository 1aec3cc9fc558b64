// The job queue and the kinds its workers serve: refusing unserved and unknown kinds, `waiting`,
// and the events and listener calls when a kind's served state changes.
#include <utility>

#include "absl/strings/match.h"
#include "gateway/job_queue.h"
#include "gtest/gtest.h"
#include "tests/testing/fake_clock.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

using Kinds = std::vector<std::string>;

constexpr int64_t kLeaseMs = 1000;
constexpr int64_t kLivenessMs = 3 * kLeaseMs;  // the default

class JobQueueKindsTest : public ::testing::Test {
 protected:
  void SetUp() override { Open({}); }

  void Open(std::vector<std::string> known_kinds) {
    queue_.reset();
    blobs_.reset();
    db_.reset();
    absl::StatusOr<std::unique_ptr<RocksDatabase>> db =
        RocksDatabase::Open(dir_.path() + "/db", RocksDatabaseOptions());
    ASSERT_TRUE(db.ok()) << db.status();
    db_ = *std::move(db);
    blobs_ = std::make_unique<BlobStore>(db_.get(), &clock_);
    JobQueueOptions options;
    options.lease_ms = kLeaseMs;
    options.known_kinds = std::move(known_kinds);
    absl::StatusOr<std::unique_ptr<JobQueue>> queue =
        JobQueue::Open(db_.get(), blobs_.get(), options, &clock_);
    ASSERT_TRUE(queue.ok()) << queue.status();
    queue_ = *std::move(queue);
  }

  absl::StatusOr<v1::SubmitJobResponse> Submit(const std::string& kind, bool queue_unserved,
                                               const std::string& key = "",
                                               std::vector<std::string> deps = {}) {
    clock_.Advance(1);
    v1::SubmitJobRequest request;
    request.set_kind(kind);
    request.set_queue_unserved(queue_unserved);
    request.set_idempotency_key(key);
    for (const std::string& dep : deps) request.add_depends_on(dep);
    return queue_->Submit(request);
  }

  // A lease call that finds no work (or takes whatever is ready) and so announces `kinds`.
  std::optional<v1::Job> Announce(const std::string& worker_id, Kinds kinds) {
    absl::StatusOr<std::optional<v1::Job>> job =
        queue_->Lease(worker_id, kinds, absl::ZeroDuration());
    EXPECT_TRUE(job.ok()) << job.status();
    return job.ok() ? *job : std::nullopt;
  }

  // Every event the watch holds now.
  std::vector<v1::Job> Drain(JobWatch& watch) {
    std::vector<v1::Job> jobs;
    while (true) {
      absl::StatusOr<std::optional<v1::JobEvent>> event = watch.Next(absl::ZeroDuration());
      if (!event.ok() || !event->has_value()) return jobs;
      jobs.push_back((*event)->job());
    }
  }

  TempDir dir_;
  FakeClock clock_;
  std::unique_ptr<RocksDatabase> db_;
  std::unique_ptr<BlobStore> blobs_;
  std::unique_ptr<JobQueue> queue_;
};

TEST_F(JobQueueKindsTest, RefusesAKindNoLiveWorkerServesAndWritesNothing) {
  absl::StatusOr<v1::SubmitJobResponse> refused = Submit("grond", false, "key-1");
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(refused.status().message(),
            "no worker serves kind 'grond' (served now: none); submit with queue_unserved to "
            "queue it anyway");
  EXPECT_EQ(queue_->active_jobs(), 0u);
  EXPECT_EQ(queue_->List(v1::ListJobsRequest())->jobs_size(), 0);
  // Nor was the idempotency key taken: the same key queues a job once the kind is served.
  Announce("w1/0", {"checksum", "ingest"});
  Announce("w2/0", {"ground"});
  absl::StatusOr<v1::SubmitJobResponse> accepted = Submit("ground", false, "key-1");
  ASSERT_TRUE(accepted.ok()) << accepted.status();
  EXPECT_FALSE(accepted->deduplicated());

  refused = Submit("grond", false);
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_TRUE(absl::StrContains(refused.status().message(),
                                "no worker serves kind 'grond' (served now: checksum, ground, "
                                "ingest)"))
      << refused.status();
}

TEST_F(JobQueueKindsTest, QueueUnservedQueuesAnywayAndTheJobSaysWhyItWaits) {
  absl::StatusOr<v1::SubmitJobResponse> queued = Submit("ground", true);
  ASSERT_TRUE(queued.ok()) << queued.status();
  EXPECT_EQ(queued->job().state(), v1::QUEUED);
  EXPECT_EQ(queued->job().waiting(), "no worker serves ground");
  EXPECT_EQ(queue_->Get(queued->job().id())->waiting(), "no worker serves ground");
  EXPECT_EQ(queue_->List(v1::ListJobsRequest())->jobs(0).waiting(), "no worker serves ground");

  std::optional<v1::Job> leased = Announce("w1/0", {"ground"});
  ASSERT_TRUE(leased.has_value());
  EXPECT_TRUE(leased->waiting().empty());
  EXPECT_TRUE(queue_->Get(queued->job().id())->waiting().empty());
}

TEST_F(JobQueueKindsTest, AnUnknownKindIsInvalidUnlessQueuedAnyway) {
  Open({"ingest", "ground", "checksum"});
  Announce("w1/0", {"ingest"});
  absl::StatusOr<v1::SubmitJobResponse> refused = Submit("grond", false);
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(absl::StrContains(refused.status().message(),
                                "unknown kind 'grond' (known: checksum, ground, ingest)"))
      << refused.status();
  // A known kind whose workers are all away is a different matter.
  refused = Submit("ground", false);
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_TRUE(absl::StrContains(refused.status().message(), "served now: ingest"))
      << refused.status();
  EXPECT_TRUE(Submit("grond", true).ok());
  EXPECT_TRUE(Submit("ingest", false).ok());
}

TEST_F(JobQueueKindsTest, ADuplicateSubmissionReturnsTheExistingJobFirst) {
  absl::StatusOr<v1::SubmitJobResponse> first = Submit("ground", true, "survey-7-ground");
  ASSERT_TRUE(first.ok());
  absl::StatusOr<v1::SubmitJobResponse> again = Submit("ground", false, "survey-7-ground");
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_TRUE(again->deduplicated());
  EXPECT_EQ(again->job().id(), first->job().id());
}

TEST_F(JobQueueKindsTest, AWorkerStopsServingWhenSilentButNotWhileBusy) {
  Announce("idle/0", {"ingest"});
  ASSERT_TRUE(Submit("ground", true).ok());
  std::optional<v1::Job> job = Announce("busy/0", {"ground"});
  ASSERT_TRUE(job.has_value());
  // The busy worker only heartbeats; the idle one says nothing.
  for (int i = 0; i < 4; ++i) {
    clock_.Advance(kLeaseMs - 1);
    v1::HeartbeatRequest beat;
    beat.set_job_id(job->id());
    beat.set_lease_epoch(job->lease_epoch());
    beat.set_worker_id("busy/0");
    ASSERT_TRUE(queue_->Heartbeat(beat).ok());
  }
  ASSERT_GT(4 * (kLeaseMs - 1), kLivenessMs);
  EXPECT_TRUE(Submit("ground", false).ok());
  EXPECT_EQ(Submit("ingest", false).status().code(), absl::StatusCode::kFailedPrecondition);
}

TEST_F(JobQueueKindsTest, AHeartbeatAfterARestartKeepsTheKindOfItsJobServed) {
  ASSERT_TRUE(Submit("ground", true).ok());
  std::optional<v1::Job> job = Announce("w1/0", {"ground"});
  ASSERT_TRUE(job.has_value());
  Open({});
  EXPECT_EQ(Submit("ground", false).status().code(), absl::StatusCode::kFailedPrecondition);
  // A worker from before the change to HeartbeatRequest: the lease names it.
  v1::HeartbeatRequest beat;
  beat.set_job_id(job->id());
  beat.set_lease_epoch(job->lease_epoch());
  ASSERT_TRUE(queue_->Heartbeat(beat).ok());
  EXPECT_TRUE(Submit("ground", false).ok());
}

TEST_F(JobQueueKindsTest, WatchersSeeAJobStartWaiting) {
  // The blocker keeps `job` from being leased, so it stays QUEUED while its kind comes and goes.
  absl::StatusOr<v1::SubmitJobResponse> blocker = Submit("blocker", true);
  ASSERT_TRUE(blocker.ok());
  absl::StatusOr<v1::SubmitJobResponse> job = Submit("ground", true, "", {blocker->job().id()});
  ASSERT_TRUE(job.ok());
  std::unique_ptr<JobWatch> watch = queue_->Watch("");

  // A kind becoming served publishes nothing (the lease that follows does; a backlog of
  // thousands would otherwise flood every watch), but reads show the job no longer waiting.
  EXPECT_FALSE(Announce("w1/0", {"ground"}).has_value());
  EXPECT_TRUE(Drain(*watch).empty());
  EXPECT_TRUE(queue_->Get(job->job().id())->waiting().empty());
  EXPECT_EQ(queue_->Get(blocker->job().id())->waiting(), "no worker serves blocker");

  EXPECT_FALSE(Announce("w1/0", {"ground"}).has_value());
  EXPECT_TRUE(Drain(*watch).empty()) << "nothing changed";

  clock_.Advance(kLivenessMs + 1);
  ASSERT_TRUE(queue_->ExpireLeases().ok());
  std::vector<v1::Job> events = Drain(*watch);
  ASSERT_EQ(events.size(), 1u) << "only the job of the kind that changed";
  EXPECT_EQ(events[0].id(), job->job().id());
  EXPECT_EQ(events[0].waiting(), "no worker serves ground");
}

TEST_F(JobQueueKindsTest, TheListenerHearsEachKindsServedState) {
  Open({"ground", "ingest"});
  Announce("w1/0", {"ingest", "test.steps"});
  std::vector<std::pair<std::string, bool>> heard;
  queue_->SetServedListener(
      [&heard](const std::string& kind, bool served) { heard.emplace_back(kind, served); });
  using Heard = std::vector<std::pair<std::string, bool>>;
  EXPECT_EQ(heard, (Heard{{"ground", false}, {"ingest", true}, {"test.steps", true}}));

  heard.clear();
  Announce("w2/0", {"ground"});
  EXPECT_EQ(heard, (Heard{{"ground", true}}));

  heard.clear();
  clock_.Advance(kLivenessMs / 2);
  Announce("w2/0", {"ground"});
  clock_.Advance(kLivenessMs / 2 + 1);
  ASSERT_TRUE(queue_->ExpireLeases().ok());
  EXPECT_EQ(heard, (Heard{{"ingest", false}, {"test.steps", false}}));

  queue_->SetServedListener(nullptr);
  clock_.Advance(kLivenessMs + 1);
  ASSERT_TRUE(queue_->ExpireLeases().ok());
  EXPECT_EQ(heard.size(), 2u);
}

}  // namespace
}  // namespace scanforge
