#include "gateway/job_queue.h"

#include "common/store/local_store.h"
#include "gtest/gtest.h"
#include "scanforge/v1/ground.pb.h"
#include "tests/testing/fake_clock.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

using ::testing::Test;

class JobQueueTest : public Test {
 protected:
  void SetUp() override { Open(); }

  void Open() {
    absl::StatusOr<std::unique_ptr<RocksDatabase>> db =
        RocksDatabase::Open(dir_.path() + "/db", RocksDatabaseOptions());
    ASSERT_TRUE(db.ok()) << db.status();
    db_ = *std::move(db);
    blobs_ = std::make_unique<BlobStore>(db_.get(), &clock_);
    JobQueueOptions options;
    options.lease_ms = 1000;
    options.backoff_initial_ms = 100;
    options.backoff_max_ms = 400;
    options.default_max_attempts = 3;
    absl::StatusOr<std::unique_ptr<JobQueue>> queue =
        JobQueue::Open(db_.get(), blobs_.get(), options, &clock_);
    ASSERT_TRUE(queue.ok()) << queue.status();
    queue_ = *std::move(queue);
  }

  // Simulates a gateway restart: everything in memory is dropped, RocksDB reopened.
  void Reopen() {
    queue_.reset();
    blobs_.reset();
    db_.reset();
    Open();
  }

  v1::Job Submit(const std::string& kind, int priority = 0, std::vector<std::string> deps = {},
                 const std::string& key = "") {
    clock_.Advance(1);  // distinct creation times keep ids in submission order
    v1::SubmitJobRequest request;
    request.set_kind(kind);
    request.set_priority(priority);
    for (const std::string& dep : deps) request.add_depends_on(dep);
    request.set_idempotency_key(key);
    // These tests are of queue semantics, not of which kinds workers serve.
    request.set_queue_unserved(true);
    absl::StatusOr<v1::SubmitJobResponse> response = queue_->Submit(request);
    EXPECT_TRUE(response.ok()) << response.status();
    return response.ok() ? response->job() : v1::Job();
  }

  std::optional<v1::Job> Lease(std::vector<std::string> kinds = {"k"}) {
    absl::StatusOr<std::optional<v1::Job>> job = queue_->Lease("w1", kinds, absl::ZeroDuration());
    EXPECT_TRUE(job.ok()) << job.status();
    return job.ok() ? *job : std::nullopt;
  }

  absl::Status Complete(const v1::Job& job) {
    v1::CompleteRequest request;
    request.set_job_id(job.id());
    request.set_lease_epoch(job.lease_epoch());
    return queue_->Complete(request);
  }

  absl::Status Fail(const v1::Job& job, bool retryable, bool release = false) {
    v1::FailRequest request;
    request.set_job_id(job.id());
    request.set_lease_epoch(job.lease_epoch());
    request.set_error("boom");
    request.set_retryable(retryable);
    request.set_release(release);
    return queue_->Fail(request);
  }

  v1::JobState StateOf(const std::string& id) { return queue_->Get(id)->state(); }

  TempDir dir_;
  FakeClock clock_;
  std::unique_ptr<RocksDatabase> db_;
  std::unique_ptr<BlobStore> blobs_;
  std::unique_ptr<JobQueue> queue_;
};

TEST_F(JobQueueTest, RunsAJobThroughItsStates) {
  // The worker announces "k" first, so the watch sees no event of the job ceasing to wait.
  EXPECT_FALSE(Lease().has_value());
  std::unique_ptr<JobWatch> watch = queue_->Watch("");
  v1::Job job = Submit("k");
  EXPECT_TRUE(job.waiting().empty());
  EXPECT_EQ(job.state(), v1::QUEUED);
  EXPECT_EQ(job.max_attempts(), 3);

  std::optional<v1::Job> leased = Lease();
  ASSERT_TRUE(leased.has_value());
  EXPECT_EQ(leased->id(), job.id());
  EXPECT_EQ(leased->state(), v1::RUNNING);
  EXPECT_EQ(leased->attempt(), 1);
  EXPECT_EQ(leased->lease_epoch(), 1u);
  EXPECT_FALSE(Lease().has_value());

  v1::HeartbeatRequest beat;
  beat.set_job_id(job.id());
  beat.set_lease_epoch(1);
  beat.mutable_progress()->set_stage("read");
  beat.mutable_progress()->set_fraction(0.5);
  absl::StatusOr<v1::HeartbeatResponse> reply = queue_->Heartbeat(beat);
  ASSERT_TRUE(reply.ok());
  EXPECT_FALSE(reply->cancelled());
  EXPECT_FALSE(reply->lease_lost());
  EXPECT_EQ(queue_->Get(job.id())->progress().fraction(), 0.5);

  ASSERT_TRUE(Complete(*leased).ok());
  EXPECT_EQ(StateOf(job.id()), v1::SUCCEEDED);
  EXPECT_EQ(queue_->active_jobs(), 0u);

  std::vector<v1::JobState> seen;
  std::vector<double> fractions;
  while (true) {
    absl::StatusOr<std::optional<v1::JobEvent>> event = watch->Next(absl::ZeroDuration());
    ASSERT_TRUE(event.ok());
    if (!event->has_value()) break;
    seen.push_back((*event)->job().state());
    fractions.push_back((*event)->job().progress().fraction());
  }
  EXPECT_EQ(seen, (std::vector<v1::JobState>{v1::QUEUED, v1::RUNNING, v1::RUNNING, v1::SUCCEEDED}));
  EXPECT_EQ(fractions[2], 0.5);
}

TEST_F(JobQueueTest, LeasesByPriorityThenAgeAndOnlyServedKinds) {
  v1::Job low = Submit("k", 0);
  v1::Job other = Submit("other", 9);
  v1::Job high = Submit("k", 5);
  v1::Job low2 = Submit("k", 0);
  EXPECT_EQ(Lease()->id(), high.id());
  EXPECT_EQ(Lease()->id(), low.id());
  EXPECT_EQ(Lease()->id(), low2.id());
  EXPECT_FALSE(Lease().has_value());
  EXPECT_EQ(Lease({"k", "other"})->id(), other.id());
}

TEST_F(JobQueueTest, ExpiredLeaseRequeuesWithBackoffAndFencesTheOldWorker) {
  v1::Job job = Submit("k");
  v1::Job first = *Lease();
  clock_.Advance(999);
  EXPECT_EQ(*queue_->ExpireLeases(), 0);
  clock_.Advance(2);
  EXPECT_EQ(*queue_->ExpireLeases(), 1);

  v1::Job requeued = *queue_->Get(job.id());
  EXPECT_EQ(requeued.state(), v1::QUEUED);
  EXPECT_EQ(requeued.attempt(), 1);
  EXPECT_NE(requeued.error().find("lease expired"), std::string::npos);
  EXPECT_FALSE(Lease().has_value()) << "backoff of 100 ms not honoured";
  clock_.Advance(100);
  v1::Job second = *Lease();
  EXPECT_EQ(second.attempt(), 2);
  EXPECT_EQ(second.lease_epoch(), 2u);

  // The first worker comes back: everything it says is refused.
  EXPECT_EQ(Complete(first).code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(Fail(first, true).code(), absl::StatusCode::kFailedPrecondition);
  v1::HeartbeatRequest beat;
  beat.set_job_id(job.id());
  beat.set_lease_epoch(first.lease_epoch());
  EXPECT_TRUE(queue_->Heartbeat(beat)->lease_lost());
  LocalStore store(db_.get(), blobs_.get(), queue_.get());
  StoreWrite write{Family::kTiles, "t/1", "stale", false};
  EXPECT_EQ(store.Write(Fence{job.id(), first.lease_epoch()}, {&write, 1}).code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(store.PutBlob(Fence{job.id(), first.lease_epoch()}, "r", "", "x").status().code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(store.Write(Fence{"", 0}, {&write, 1}).code(), absl::StatusCode::kPermissionDenied);
  EXPECT_FALSE(store.Get(Family::kTiles, "t/1")->has_value());

  // The current one may write and complete.
  EXPECT_TRUE(store.Write(Fence{job.id(), second.lease_epoch()}, {&write, 1}).ok());
  EXPECT_TRUE(Complete(second).ok());
  EXPECT_EQ(StateOf(job.id()), v1::SUCCEEDED);
}

TEST_F(JobQueueTest, FailsAfterMaxAttemptsWithTheLastError) {
  v1::Job job = Submit("k");
  for (int attempt = 1; attempt <= 3; ++attempt) {
    clock_.Advance(1000);
    std::optional<v1::Job> leased = Lease();
    ASSERT_TRUE(leased.has_value()) << "attempt " << attempt;
    EXPECT_EQ(leased->attempt(), attempt);
    ASSERT_TRUE(Fail(*leased, /*retryable=*/true).ok());
  }
  v1::Job failed = *queue_->Get(job.id());
  EXPECT_EQ(failed.state(), v1::FAILED);
  EXPECT_EQ(failed.error(), "boom");
  clock_.Advance(1000);
  EXPECT_FALSE(Lease().has_value());
}

TEST_F(JobQueueTest, BackoffDoublesUpToItsMaximum) {
  v1::Job job = Submit("k");
  std::vector<int64_t> waits;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    v1::Job leased = *Lease();
    ASSERT_TRUE(Fail(leased, true).ok());
    v1::Job queued = *queue_->Get(job.id());
    waits.push_back(queued.not_before_ms() - clock_.NowMs());
    clock_.Advance(waits.back());
  }
  EXPECT_EQ(waits, (std::vector<int64_t>{100, 200}));
}

TEST_F(JobQueueTest, BadInputFailsAtOnceAndReleaseKeepsTheAttempt) {
  v1::Job bad = Submit("k");
  ASSERT_TRUE(Fail(*Lease(), /*retryable=*/false).ok());
  EXPECT_EQ(StateOf(bad.id()), v1::FAILED);

  v1::Job job = Submit("k");
  v1::Job leased = *Lease();
  ASSERT_TRUE(Fail(leased, true, /*release=*/true).ok());
  v1::Job released = *queue_->Get(job.id());
  EXPECT_EQ(released.state(), v1::QUEUED);
  EXPECT_EQ(released.attempt(), 0);
  v1::Job again = *Lease();
  EXPECT_EQ(again.attempt(), 1);
  EXPECT_EQ(again.lease_epoch(), 2u);
}

TEST_F(JobQueueTest, DependenciesOrderAndPropagateFailure) {
  v1::Job a = Submit("k");
  v1::Job b = Submit("k", 10, {a.id()});
  v1::Job c = Submit("k", 10, {b.id()});
  // b outranks a but must wait for it.
  v1::Job leased = *Lease();
  EXPECT_EQ(leased.id(), a.id());
  EXPECT_FALSE(Lease().has_value());
  ASSERT_TRUE(Complete(leased).ok());
  v1::Job b_leased = *Lease();
  EXPECT_EQ(b_leased.id(), b.id());
  ASSERT_TRUE(Fail(b_leased, /*retryable=*/false).ok());
  v1::Job c_now = *queue_->Get(c.id());
  EXPECT_EQ(c_now.state(), v1::FAILED);
  EXPECT_NE(c_now.error().find(b.id()), std::string::npos);

  // A job submitted after its dependency failed fails at once; an unknown one is refused.
  v1::Job d = Submit("k", 0, {b.id()});
  EXPECT_EQ(d.state(), v1::FAILED);
  v1::SubmitJobRequest unknown;
  unknown.set_kind("k");
  unknown.add_depends_on("jnope");
  unknown.set_queue_unserved(true);
  EXPECT_EQ(queue_->Submit(unknown).status().code(), absl::StatusCode::kNotFound);
  // A job whose dependency already succeeded is ready at once.
  v1::Job e = Submit("k", 0, {a.id()});
  EXPECT_EQ(Lease()->id(), e.id());
}

TEST_F(JobQueueTest, AJobWithoutASurveyIsFiledUnderTheSurveyItsParamsName) {
  v1::GroundParams params;
  params.set_survey_id("s-from-params");
  v1::SubmitJobRequest request;
  request.set_kind("k");
  request.set_queue_unserved(true);
  request.mutable_params()->PackFrom(params);
  absl::StatusOr<v1::SubmitJobResponse> response = queue_->Submit(request);
  ASSERT_TRUE(response.ok()) << response.status();
  EXPECT_EQ(response->job().survey_id(), "s-from-params");
  // The request's own survey wins; params without a survey_id leave it empty.
  request.set_survey_id("s-from-request");
  EXPECT_EQ(queue_->Submit(request)->job().survey_id(), "s-from-request");
  v1::SubmitJobRequest bare;
  bare.set_kind("k");
  bare.set_queue_unserved(true);
  bare.mutable_params()->PackFrom(v1::GroundLengths());
  EXPECT_EQ(queue_->Submit(bare)->job().survey_id(), "");
}

TEST_F(JobQueueTest, IdempotentSubmitReturnsTheSameJob) {
  v1::Job first = Submit("k", 0, {}, "upload-42");
  v1::SubmitJobRequest again;
  again.set_kind("k");
  again.set_idempotency_key("upload-42");
  absl::StatusOr<v1::SubmitJobResponse> response = queue_->Submit(again);
  ASSERT_TRUE(response.ok());
  EXPECT_TRUE(response->deduplicated());
  EXPECT_EQ(response->job().id(), first.id());
  Reopen();
  response = queue_->Submit(again);
  EXPECT_EQ(response->job().id(), first.id());
  EXPECT_EQ(queue_->active_jobs(), 1u);
}

TEST_F(JobQueueTest, CancelStopsQueuedAndRunningJobs) {
  v1::Job queued = Submit("k");
  v1::Job dependent = Submit("k", 0, {queued.id()});
  ASSERT_EQ(queue_->Cancel(queued.id())->state(), v1::CANCELLED);
  EXPECT_EQ(StateOf(dependent.id()), v1::FAILED);
  EXPECT_FALSE(Lease().has_value());

  v1::Job running = Submit("k");
  v1::Job leased = *Lease();
  ASSERT_TRUE(queue_->Cancel(running.id()).ok());
  v1::HeartbeatRequest beat;
  beat.set_job_id(running.id());
  beat.set_lease_epoch(leased.lease_epoch());
  absl::StatusOr<v1::HeartbeatResponse> reply = queue_->Heartbeat(beat);
  EXPECT_TRUE(reply->cancelled());
  EXPECT_FALSE(reply->lease_lost());
  EXPECT_EQ(Complete(leased).code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(StateOf(running.id()), v1::CANCELLED);
  EXPECT_EQ(queue_->Cancel(running.id()).status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(queue_->Cancel("jnope").status().code(), absl::StatusCode::kNotFound);
}

TEST_F(JobQueueTest, RestartKeepsEveryJobAndRunningLeases) {
  v1::Job done = Submit("k");
  ASSERT_TRUE(Complete(*Lease()).ok());
  v1::Job running = Submit("k");
  v1::Job leased = *Lease();
  v1::Job waiting = Submit("k");
  v1::Job dependent = Submit("k", 0, {waiting.id()});
  Reopen();

  EXPECT_EQ(StateOf(done.id()), v1::SUCCEEDED);
  EXPECT_EQ(StateOf(running.id()), v1::RUNNING);
  EXPECT_EQ(StateOf(waiting.id()), v1::QUEUED);
  EXPECT_EQ(StateOf(dependent.id()), v1::QUEUED);
  EXPECT_EQ(queue_->active_jobs(), 3u);
  // The worker that held the lease before the restart can still finish.
  ASSERT_TRUE(Complete(leased).ok());
  v1::Job next = *Lease();
  EXPECT_EQ(next.id(), waiting.id());
  ASSERT_TRUE(Complete(next).ok());
  EXPECT_EQ(Lease()->id(), dependent.id());
}

TEST_F(JobQueueTest, CompletionCommitsResultsAndWritesAtomically) {
  v1::Job job = Submit("k");
  v1::Job leased = *Lease();
  LocalStore store(db_.get(), blobs_.get(), queue_.get());
  absl::StatusOr<BlobInfo> blob =
      store.PutBlob(Fence{job.id(), leased.lease_epoch()}, "report.json", "application/json", "{}");
  ASSERT_TRUE(blob.ok()) << blob.status();
  EXPECT_EQ(blob->job_id, job.id());

  v1::CompleteRequest bad;
  bad.set_job_id(job.id());
  bad.set_lease_epoch(leased.lease_epoch());
  v1::ResultRef* missing = bad.add_results();
  missing->set_name("ghost.png");
  missing->set_blob_id("bnope");
  v1::StoreWrite* survey = bad.add_writes();
  survey->set_family(v1::SURVEYS);
  survey->set_key("s1");
  survey->set_value("record");
  EXPECT_EQ(queue_->Complete(bad).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(StateOf(job.id()), v1::RUNNING);
  EXPECT_FALSE(store.Get(Family::kSurveys, "s1")->has_value()) << "half a result is visible";

  v1::CompleteRequest good = bad;
  good.mutable_results(0)->set_name("report.json");
  good.mutable_results(0)->set_blob_id(blob->id);
  ASSERT_TRUE(queue_->Complete(good).ok());
  v1::Job finished = *queue_->Get(job.id());
  ASSERT_EQ(finished.results_size(), 1);
  EXPECT_EQ(finished.results(0).size_bytes(), 2);
  EXPECT_EQ(finished.results(0).media_type(), "application/json");
  EXPECT_EQ(**store.Get(Family::kSurveys, "s1"), "record");
}

TEST_F(JobQueueTest, ListsNewestFirstWithFiltersAndPages) {
  std::vector<std::string> ids;
  for (int i = 0; i < 5; ++i) ids.push_back(Submit(i % 2 == 0 ? "k" : "other").id());
  ASSERT_TRUE(Complete(*Lease()).ok());  // ids[0]

  v1::ListJobsRequest request;
  request.set_page_size(2);
  absl::StatusOr<v1::ListJobsResponse> page = queue_->List(request);
  ASSERT_TRUE(page.ok());
  ASSERT_EQ(page->jobs_size(), 2);
  EXPECT_EQ(page->jobs(0).id(), ids[4]);
  EXPECT_EQ(page->jobs(1).id(), ids[3]);
  request.set_page_token(page->next_page_token());
  page = queue_->List(request);
  EXPECT_EQ(page->jobs(0).id(), ids[2]);

  v1::ListJobsRequest filtered;
  filtered.set_kind("k");
  filtered.add_states(v1::QUEUED);
  page = queue_->List(filtered);
  ASSERT_EQ(page->jobs_size(), 2);
  EXPECT_EQ(page->jobs(0).id(), ids[4]);
  EXPECT_EQ(page->jobs(1).id(), ids[2]);
  EXPECT_TRUE(page->next_page_token().empty());

  v1::ListJobsRequest too_big;
  too_big.set_page_size(5000);
  EXPECT_EQ(queue_->List(too_big).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(JobQueueTest, RejectsBadSubmissions) {
  v1::SubmitJobRequest no_kind;
  EXPECT_EQ(queue_->Submit(no_kind).status().code(), absl::StatusCode::kInvalidArgument);
  v1::SubmitJobRequest attempts;
  attempts.set_kind("k");
  attempts.set_max_attempts(-1);
  EXPECT_EQ(queue_->Submit(attempts).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(JobQueueTest, LongPollWakesOnSubmit) {
  std::thread submitter([this] {
    absl::SleepFor(absl::Milliseconds(100));
    Submit("k");
  });
  absl::StatusOr<std::optional<v1::Job>> job =
      queue_->Lease("w1", std::vector<std::string>{"k"}, absl::Seconds(10));
  submitter.join();
  ASSERT_TRUE(job.ok());
  EXPECT_TRUE(job->has_value());
}

}  // namespace
}  // namespace scanforge
