// The ingest and ground services in the real scanforge-worker: uploaded files become a survey
// atomically, again the same survey when re-ingested, and a bad file fails the job leaving no
// survey; a simulated survey ingested and segmented through a remote worker.
#include <google/protobuf/util/json_util.h>

#include <map>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "scanforge/v1/ground.pb.h"
#include "scanforge/v1/ingest.pb.h"
#include "scanforge/v1/survey.pb.h"
#include "tests/integration/cluster.h"
#include "tests/integration/survey_jobs.h"

namespace scanforge {
namespace {

std::optional<v1::SurveyRecord> Survey(Cluster& cluster, const std::string& id) {
  v1::StoreGetRequest request;
  request.set_family(v1::SURVEYS);
  request.set_key(id);
  v1::StoreGetResponse response;
  EXPECT_TRUE(
      cluster.Stores()->Get(cluster.Context(Cluster::kWorker).get(), request, &response).ok());
  if (!response.found()) return std::nullopt;
  v1::SurveyRecord record;
  EXPECT_TRUE(record.ParseFromString(response.value()));
  return record;
}

TEST(IngestIntegrationTest, UploadedFilesBecomeASurveyOnceAndAgainTheSame) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("ingest", {"--services=ingest"}, SCANFORGE_WORKER_BIN);
  std::string xyz;
  for (int i = 0; i < 30000; ++i) {
    absl::StrAppend(&xyz, (i % 300) * 0.1, " ", (i / 300) * 0.1, " ", 0.001 * (i % 7), "\n");
  }
  const std::string blob = cluster.Upload("floor.xyz", xyz);
  v1::Job job = Ingest(cluster, {blob});
  ASSERT_EQ(job.state(), v1::SUCCEEDED) << job.error();
  ASSERT_EQ(job.results_size(), 1);
  v1::IngestReport report = Report(cluster, job);
  EXPECT_EQ(report.point_count(), 30000u);
  EXPECT_EQ(report.scans(), 1u);
  EXPECT_EQ(report.tiles(), 3u);  // 30 m x 10 m at 10 m tiles
  std::optional<v1::SurveyRecord> survey = Survey(cluster, report.survey_id());
  ASSERT_TRUE(survey.has_value());
  EXPECT_EQ(survey->point_count(), 30000u);
  EXPECT_FALSE(survey->has_origins());
  EXPECT_NEAR(survey->bounds().max().x(), 29.9, 1e-6);

  v1::Job again = Ingest(cluster, {blob});
  ASSERT_EQ(again.state(), v1::SUCCEEDED);
  EXPECT_EQ(Report(cluster, again).survey_id(), report.survey_id());
  EXPECT_EQ(Survey(cluster, report.survey_id())->point_count(), 30000u);
}

TEST(IngestIntegrationTest, ABadFileFailsTheJobWithItsLocationAndStoresNoSurvey) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("ingest", {"--services=ingest"}, SCANFORGE_WORKER_BIN);
  const std::string good = cluster.Upload("ok.xyz", "1 2 3\n4 5 6\n");
  const std::string bad = cluster.Upload("broken.xyz", "1 2 3\n4 five 6\n");
  v1::Job job = Ingest(cluster, {good, bad});
  EXPECT_EQ(job.state(), v1::FAILED);
  EXPECT_EQ(job.attempt(), 1) << "a bad file must not be retried";
  EXPECT_TRUE(absl::StrContains(job.error(), "broken.xyz")) << job.error();
  EXPECT_TRUE(absl::StrContains(job.error(), "2")) << "the line at fault: " << job.error();
  EXPECT_EQ(job.results_size(), 0);
}

// A simulated warehouse through a remote worker (tiles read over the StoreService): ingest, then
// the ground job, whose deliverables are the job's results.
TEST(GroundIntegrationTest, SimulatedSurveyIngestedThenSegmented) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("w", {"--services=ingest,ground"}, SCANFORGE_WORKER_BIN);
  const v1::Job ingest = IngestSimulatedHall(cluster);
  ASSERT_EQ(ingest.state(), v1::SUCCEEDED) << ingest.error();
  const v1::IngestReport ingested = Report(cluster, ingest);

  v1::GroundParams params;
  params.set_survey_id(ingested.survey_id());
  params.set_skip_classified_las(true);
  v1::SubmitJobRequest request;
  request.set_kind("ground");
  request.mutable_params()->PackFrom(params);
  request.set_queue_unserved(true);  // the worker may not have announced itself yet
  v1::SubmitJobResponse response;
  ASSERT_TRUE(cluster.Jobs()->Submit(cluster.Context().get(), request, &response).ok());
  v1::Job job = cluster.WaitFor(response.job().id(), IsDone, absl::Seconds(120));
  ASSERT_EQ(job.state(), v1::SUCCEEDED) << job.error();
  std::map<std::string, std::string> results;
  for (const v1::ResultRef& result : job.results()) results[result.name()] = result.blob_id();
  for (const char* name : {"ground.json", "ground.e57", "height_grid.f32", "height_grid.json",
                           "height_map.png", "deviation_map.png", "ground_analysis.png"}) {
    EXPECT_TRUE(results.contains(name)) << name;
  }
  EXPECT_FALSE(results.contains("classified.las"));
  v1::GroundReport report;
  const std::string json = cluster.Download(results["ground.json"], Cluster::kViewer);
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(json, &report).ok()) << json;
  EXPECT_EQ(report.survey_id(), ingested.survey_id());
  EXPECT_EQ(report.survey_points(), ingested.point_count());
  EXPECT_GT(report.ground_points(), 0u);
  EXPECT_EQ(report.phases_size(), 8);  // phases 1-6, classify, gap_filling, maps

  // A survey that does not exist fails at once, naming it.
  params.set_survey_id("no-such-survey");
  request.mutable_params()->PackFrom(params);
  ASSERT_TRUE(cluster.Jobs()->Submit(cluster.Context().get(), request, &response).ok());
  v1::Job missing = cluster.WaitFor(response.job().id(), IsDone, absl::Seconds(30));
  EXPECT_EQ(missing.state(), v1::FAILED);
  EXPECT_EQ(missing.attempt(), 1);
  EXPECT_TRUE(absl::StrContains(missing.error(), "no-such-survey")) << missing.error();
}

}  // namespace
}  // namespace scanforge
