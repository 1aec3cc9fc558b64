// Real gateway and worker processes on loopback: job flow, retries, restarts, cancellation,
// dependencies, idempotency, fencing, and which job kinds the workers serve.
#include <signal.h>

#include "absl/strings/match.h"
#include "absl/time/clock.h"
#include "gtest/gtest.h"
#include "tests/integration/cluster.h"

namespace scanforge {
namespace {

auto StateIs(v1::JobState state) {
  return [state](const v1::Job& job) { return job.state() == state; };
}

TEST(JobsIntegrationTest, JobFlowsThroughItsStatesWithProgressOnWatch) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("w1");
  v1::Job job = cluster.Submit("test.steps", R"({"steps": 8, "step_ms": 150})");

  auto context = cluster.Context(Cluster::kViewer, absl::Seconds(30));
  v1::WatchJobsRequest request;
  request.set_job_id(job.id());
  auto stream = cluster.Jobs(Cluster::kViewer)->Watch(context.get(), request);
  std::vector<v1::JobState> states;
  std::vector<double> fractions;
  v1::JobEvent event;
  while (stream->Read(&event)) {
    if (states.empty() || states.back() != event.job().state()) {
      states.push_back(event.job().state());
    }
    if (event.job().state() == v1::RUNNING && event.job().progress().fraction() > 0) {
      fractions.push_back(event.job().progress().fraction());
    }
  }
  ASSERT_TRUE(stream->Finish().ok());
  // The stream of one job ends by itself with the outcome.
  EXPECT_EQ(states.back(), v1::SUCCEEDED);
  EXPECT_TRUE(states.size() >= 2 && states[states.size() - 2] == v1::RUNNING);
  ASSERT_GE(fractions.size(), 2u) << "progress did not reach the watcher";
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));

  v1::Job done = cluster.Get(job.id());
  ASSERT_EQ(done.results_size(), 1);
  EXPECT_EQ(done.results(0).name(), "out.txt");
  EXPECT_EQ(done.worker_id(), "w1/0");

  // The result is downloadable and says which attempt wrote it.
  v1::DownloadRequest download;
  download.set_blob_id(done.results(0).blob_id());
  auto download_context = cluster.Context(Cluster::kViewer);
  auto reader = cluster.Data(Cluster::kViewer)->Download(download_context.get(), download);
  std::string bytes;
  v1::DownloadChunk chunk;
  while (reader->Read(&chunk)) bytes += chunk.data();
  ASSERT_TRUE(reader->Finish().ok());
  EXPECT_EQ(bytes, job.id() + " attempt 1");
}

TEST(JobsIntegrationTest, JobOfAKilledWorkerIsRetriedByAnother) {
  Cluster cluster;
  cluster.StartGateway({"--lease_ms=1500", "--backoff_ms=100"});
  Process& first = cluster.StartWorker("doomed");
  v1::Job job = cluster.Submit("test.steps", R"({"steps": 40, "step_ms": 100})");
  cluster.WaitFor(job.id(), [](const v1::Job& j) {
    return j.state() == v1::RUNNING && j.progress().fraction() > 0;
  });
  first.Signal(SIGKILL);
  first.Wait();
  cluster.StartWorker("rescuer");
  v1::Job done = cluster.WaitFor(job.id(), StateIs(v1::SUCCEEDED), absl::Seconds(40));
  EXPECT_EQ(done.attempt(), 2);
  EXPECT_EQ(done.worker_id(), "rescuer/0");
  EXPECT_EQ(done.lease_epoch(), 2u);
  EXPECT_TRUE(absl::StrContains(cluster.ReadLog(cluster.gateway()), "lease(s) expired"));
}

TEST(JobsIntegrationTest, GatewayKilledWithSigkillRestartsWithEveryJob) {
  Cluster cluster;
  cluster.StartGateway();
  Process& worker = cluster.StartWorker("w1");
  v1::Job finished = cluster.Submit("test.steps", R"({"steps": 1, "step_ms": 1})");
  cluster.WaitFor(finished.id(), StateIs(v1::SUCCEEDED));
  worker.Signal(SIGKILL);
  worker.Wait();
  // Let the dead worker's long poll end, so the next job stays queued.
  absl::SleepFor(absl::Seconds(1));
  v1::Job queued = cluster.Submit("test.steps", R"({"steps": 1, "step_ms": 1})");
  v1::Job dependent = cluster.Submit("test.steps", R"({"steps": 1, "step_ms": 1})", {queued.id()});
  const v1::Job before = cluster.Get(finished.id());

  cluster.gateway().Signal(SIGKILL);
  cluster.gateway().Wait();
  cluster.StartGateway();

  v1::Job after = cluster.Get(finished.id());
  EXPECT_EQ(after.state(), v1::SUCCEEDED);
  EXPECT_EQ(after.SerializeAsString(), before.SerializeAsString());
  EXPECT_EQ(cluster.Get(queued.id()).state(), v1::QUEUED);
  EXPECT_EQ(cluster.Get(dependent.id()).state(), v1::QUEUED);
  cluster.StartWorker("w2");
  cluster.WaitFor(dependent.id(), StateIs(v1::SUCCEEDED));
  EXPECT_EQ(cluster.Get(queued.id()).state(), v1::SUCCEEDED);
}

TEST(JobsIntegrationTest, CancelReachesTheRunningJob) {
  Cluster cluster;
  cluster.StartGateway();
  Process& worker = cluster.StartWorker("w1");  // one slot
  v1::Job long_job = cluster.Submit("test.steps", R"({"steps": 600, "step_ms": 100})");
  cluster.WaitFor(long_job.id(), StateIs(v1::RUNNING));
  v1::CancelJobRequest cancel;
  cancel.set_id(long_job.id());
  v1::Job cancelled;
  ASSERT_TRUE(cluster.Jobs()->Cancel(cluster.Context().get(), cancel, &cancelled).ok());
  EXPECT_EQ(cancelled.state(), v1::CANCELLED);

  // The one slot is free again only if the handler stopped: a minute of steps remained.
  v1::Job next = cluster.Submit("test.steps", R"({"steps": 1, "step_ms": 1})");
  cluster.WaitFor(next.id(), StateIs(v1::SUCCEEDED), absl::Seconds(10));
  EXPECT_TRUE(absl::StrContains(cluster.ReadLog(worker), "cancelled; stopping"));
  EXPECT_EQ(cluster.Get(long_job.id()).state(), v1::CANCELLED);
}

TEST(JobsIntegrationTest, DependenciesRunInOrderAndFailuresPropagate) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("w1", {"--concurrency=2"});
  v1::Job first = cluster.Submit("test.steps", R"({"steps": 5, "step_ms": 100})");
  v1::Job second = cluster.Submit("test.steps", R"({"steps": 1, "step_ms": 1})", {first.id()});
  v1::Job broken = cluster.Submit("test.fail", R"({"retryable": 0})");
  v1::Job after_broken =
      cluster.Submit("test.steps", R"({"steps": 1, "step_ms": 1})", {broken.id()});

  v1::Job second_done = cluster.WaitFor(second.id(), StateIs(v1::SUCCEEDED));
  v1::Job first_done = cluster.Get(first.id());
  EXPECT_GE(second_done.started_ms(), first_done.finished_ms());

  v1::Job broken_done = cluster.WaitFor(broken.id(), IsDone);
  EXPECT_EQ(broken_done.state(), v1::FAILED);
  EXPECT_EQ(broken_done.attempt(), 1) << "bad input must not be retried";
  EXPECT_TRUE(absl::StrContains(broken_done.error(), "bad input"));
  v1::Job skipped = cluster.WaitFor(after_broken.id(), IsDone);
  EXPECT_EQ(skipped.state(), v1::FAILED);
  EXPECT_EQ(skipped.attempt(), 0);
}

TEST(JobsIntegrationTest, TransientFailuresAreRetriedUntilMaxAttempts) {
  Cluster cluster;
  cluster.StartGateway({"--backoff_ms=50", "--default_max_attempts=3"});
  cluster.StartWorker("w1");
  v1::Job job = cluster.Submit("test.fail", R"({"retryable": 1})");
  v1::Job done = cluster.WaitFor(job.id(), IsDone);
  EXPECT_EQ(done.state(), v1::FAILED);
  EXPECT_EQ(done.attempt(), 3);
  EXPECT_TRUE(absl::StrContains(done.error(), "transient failure"));
}

TEST(JobsIntegrationTest, ResubmitWithTheSameIdempotencyKeyReturnsTheSameJob) {
  Cluster cluster;
  cluster.StartGateway();
  v1::SubmitJobRequest request;
  request.set_kind("test.steps");
  request.set_idempotency_key("survey-7-ground");
  request.set_queue_unserved(true);  // no worker here
  v1::SubmitJobResponse first, second;
  ASSERT_TRUE(cluster.Jobs()->Submit(cluster.Context().get(), request, &first).ok());
  ASSERT_TRUE(cluster.Jobs()->Submit(cluster.Context().get(), request, &second).ok());
  EXPECT_FALSE(first.deduplicated());
  EXPECT_TRUE(second.deduplicated());
  EXPECT_EQ(first.job().id(), second.job().id());
  v1::ListJobsRequest list;
  v1::ListJobsResponse jobs;
  ASSERT_TRUE(cluster.Jobs()->List(cluster.Context().get(), list, &jobs).ok());
  EXPECT_EQ(jobs.jobs_size(), 1);
}

TEST(JobsIntegrationTest, SigtermReleasesTheLeaseWithoutUsingAnAttempt) {
  Cluster cluster;
  cluster.StartGateway();
  Process& worker = cluster.StartWorker("leaving", {"--shutdown_grace_ms=300"});
  v1::Job job = cluster.Submit("test.steps", R"({"steps": 300, "step_ms": 100})");
  cluster.WaitFor(job.id(), StateIs(v1::RUNNING));
  worker.Signal(SIGTERM);
  const int status = worker.Wait();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  v1::Job released = cluster.Get(job.id());
  EXPECT_EQ(released.state(), v1::QUEUED);
  EXPECT_EQ(released.attempt(), 0);
}

TEST(JobsIntegrationTest, AWorkerWhoseLeaseWasRegrantedCannotWriteOrComplete) {
  Cluster cluster;
  cluster.StartGateway({"--lease_ms=500", "--backoff_ms=10"});
  v1::Job job = cluster.Submit("test.steps");
  auto workers = cluster.Workers();
  v1::LeaseRequest lease;
  lease.set_worker_id("slow");
  lease.add_kinds("test.steps");
  lease.set_wait_ms(2000);
  v1::LeaseResponse stale;
  ASSERT_TRUE(workers->Lease(cluster.Context(Cluster::kWorker).get(), lease, &stale).ok());
  ASSERT_TRUE(stale.granted());
  // No heartbeat: the lease expires and another worker gets the job.
  lease.set_worker_id("fast");
  v1::LeaseResponse current;
  const absl::Time give_up = absl::Now() + absl::Seconds(10);
  while (!current.granted() && absl::Now() < give_up) {
    ASSERT_TRUE(workers->Lease(cluster.Context(Cluster::kWorker).get(), lease, &current).ok());
  }
  ASSERT_TRUE(current.granted());
  EXPECT_EQ(current.job().lease_epoch(), stale.job().lease_epoch() + 1);

  v1::StoreWriteRequest write;
  write.set_job_id(job.id());
  write.set_lease_epoch(stale.job().lease_epoch());
  v1::StoreWrite* entry = write.add_writes();
  entry->set_family(v1::TILES);
  entry->set_key("tile/0/0");
  entry->set_value("stale points");
  v1::StoreWriteResponse written;
  grpc::Status refused =
      cluster.Stores()->Write(cluster.Context(Cluster::kWorker).get(), write, &written);
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::FAILED_PRECONDITION);

  v1::BlobInfo blob;
  auto upload_context = cluster.Context(Cluster::kWorker);
  auto upload = cluster.Data(Cluster::kWorker)->Upload(upload_context.get(), &blob);
  v1::UploadRequest header;
  header.mutable_header()->set_name("result.bin");
  header.mutable_header()->set_job_id(job.id());
  header.mutable_header()->set_lease_epoch(stale.job().lease_epoch());
  upload->Write(header);
  upload->WritesDone();
  EXPECT_EQ(upload->Finish().error_code(), grpc::StatusCode::FAILED_PRECONDITION);

  v1::CompleteRequest complete;
  complete.set_job_id(job.id());
  complete.set_lease_epoch(stale.job().lease_epoch());
  v1::CompleteResponse completed;
  EXPECT_EQ(
      workers->Complete(cluster.Context(Cluster::kWorker).get(), complete, &completed).error_code(),
      grpc::StatusCode::FAILED_PRECONDITION);

  write.set_lease_epoch(current.job().lease_epoch());
  EXPECT_TRUE(
      cluster.Stores()->Write(cluster.Context(Cluster::kWorker).get(), write, &written).ok());
  complete.set_lease_epoch(current.job().lease_epoch());
  EXPECT_TRUE(
      workers->Complete(cluster.Context(Cluster::kWorker).get(), complete, &completed).ok());
  EXPECT_EQ(cluster.Get(job.id()).state(), v1::SUCCEEDED);
}

TEST(JobsIntegrationTest, AKindNoWorkerServesIsRefusedByName) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("w1");
  ASSERT_TRUE(cluster.WaitForKind("test.steps"));
  v1::SubmitJobRequest request;
  // A kind of this build (the gateway knows every service's) that no running worker serves.
  request.set_kind("ground");
  v1::SubmitJobResponse response;
  grpc::Status refused = cluster.Jobs()->Submit(cluster.Context().get(), request, &response);
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_TRUE(absl::StrContains(refused.error_message(), "no worker serves kind 'ground'"))
      << refused.error_message();
  EXPECT_TRUE(absl::StrContains(refused.error_message(), "test.steps")) << refused.error_message();
  // A typo is no kind at all: INVALID_ARGUMENT, listing the known kinds and the served ones.
  request.set_kind("test.stpes");
  refused = cluster.Jobs()->Submit(cluster.Context().get(), request, &response);
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(absl::StrContains(refused.error_message(), "unknown kind 'test.stpes'"))
      << refused.error_message();
  EXPECT_TRUE(absl::StrContains(refused.error_message(), "ground")) << refused.error_message();
  EXPECT_TRUE(absl::StrContains(refused.error_message(), "test.steps")) << refused.error_message();
  v1::ListJobsRequest list;
  v1::ListJobsResponse jobs;
  ASSERT_TRUE(cluster.Jobs()->List(cluster.Context().get(), list, &jobs).ok());
  EXPECT_EQ(jobs.jobs_size(), 0) << "a refused submission left a job behind";
}

TEST(JobsIntegrationTest, AKindIsAcceptedOnceAWorkerHasAnnouncedIt) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("w1");
  ASSERT_TRUE(cluster.WaitForKind("test.steps"))
      << cluster.ReadLog(cluster.gateway()) << cluster.ReadLog(cluster.worker("w1"));
  v1::SubmitJobRequest request;
  request.set_kind("test.steps");
  v1::SubmitJobResponse response;
  grpc::Status status = cluster.Jobs()->Submit(cluster.Context().get(), request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_TRUE(response.job().waiting().empty()) << response.job().waiting();
  EXPECT_EQ(cluster.WaitFor(response.job().id(), IsDone).state(), v1::SUCCEEDED);
}

TEST(JobsIntegrationTest, AJobQueuedForAnUnservedKindSaysWhyItWaits) {
  Cluster cluster;
  cluster.StartGateway();
  v1::SubmitJobRequest request;
  request.set_kind("test.steps");
  request.set_queue_unserved(true);
  v1::SubmitJobResponse response;
  ASSERT_TRUE(cluster.Jobs()->Submit(cluster.Context().get(), request, &response).ok());
  v1::Job queued = cluster.Get(response.job().id());
  EXPECT_EQ(queued.state(), v1::QUEUED);
  EXPECT_TRUE(absl::StrContains(queued.waiting(), "no worker serves test.steps"))
      << queued.waiting();

  // Once a worker serves the kind the job runs, and a finished job waits for nothing.
  cluster.StartWorker("w1");
  v1::Job done = cluster.WaitFor(queued.id(), IsDone);
  EXPECT_EQ(done.state(), v1::SUCCEEDED);
  EXPECT_TRUE(done.waiting().empty()) << done.waiting();
}

}  // namespace
}  // namespace scanforge
