// SurveyEditService on a real gateway: a simulated survey ingested by a real worker is cleaned,
// listed and undone over gRPC with the roles enforced and bad regions refused naming the field;
// a region relative to the floor is refused until the survey has a ground result, then drawn on
// that result's floor.

#include <google/protobuf/util/json_util.h>

#include <fstream>
#include <map>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/formats/registry.h"
#include "gtest/gtest.h"
#include "scanforge/v1/export.pb.h"
#include "scanforge/v1/ground.pb.h"
#include "scanforge/v1/survey_edit.grpc.pb.h"
#include "tests/integration/cluster.h"
#include "tests/integration/survey_jobs.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

std::unique_ptr<v1::SurveyEditService::Stub> Edits(Cluster& cluster, const std::string& token) {
  return v1::SurveyEditService::NewStub(cluster.Channel(token).channel());
}

v1::CleanRegionRequest Square(const std::string& survey_id, double x, double y, double side) {
  v1::CleanRegionRequest request;
  request.set_survey_id(survey_id);
  for (auto [dx, dy] : {std::pair{0.0, 0.0}, {side, 0.0}, {side, side}, {0.0, side}}) {
    v1::Point2* p = request.add_polygon();
    p->set_x(x + dx);
    p->set_y(y + dy);
  }
  request.set_author("integration");
  return request;
}

v1::Job RunGround(Cluster& cluster, const std::string& survey_id) {
  v1::GroundParams params;
  params.set_survey_id(survey_id);
  params.set_skip_classified_las(true);
  v1::SubmitJobRequest request;
  request.set_kind("ground");
  request.set_survey_id(survey_id);  // files the results under the survey, where edits find them
  request.mutable_params()->PackFrom(params);
  request.set_queue_unserved(true);
  v1::SubmitJobResponse response;
  EXPECT_TRUE(cluster.Jobs()->Submit(cluster.Context().get(), request, &response).ok());
  return cluster.WaitFor(response.job().id(), IsDone, absl::Seconds(120));
}

TEST(CleaningIntegrationTest, CleanListUndoThroughTheGateway) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("w", {"--services=ingest,ground"}, SCANFORGE_WORKER_BIN);
  const v1::Job ingest = IngestSimulatedHall(cluster);
  ASSERT_EQ(ingest.state(), v1::SUCCEEDED) << ingest.error();
  const std::string survey = Report(cluster, ingest).survey_id();

  // 2 x 2 m of the hall, below 1 m: floor and whatever stands on it there.
  v1::CleanRegionRequest request = Square(survey, 4, 4, 2);
  request.set_z_max(1.0);
  v1::CleanRegionResponse cleaned;
  grpc::Status status =
      Edits(cluster, Cluster::kViewer)
          ->CleanRegion(cluster.Context(Cluster::kViewer).get(), request, &cleaned);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::PERMISSION_DENIED) << "viewers do not write";
  status = Edits(cluster, Cluster::kOperator)
               ->CleanRegion(cluster.Context(Cluster::kOperator).get(), request, &cleaned);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(cleaned.record().version(), 1);
  EXPECT_EQ(cleaned.record().created_by(), "integration");
  EXPECT_GT(cleaned.count().points_changed(), 100u);
  EXPECT_EQ(cleaned.count().points_changed(), cleaned.count().points_inside());

  // A bowtie is no region; nor is z_min above z_max.
  v1::CleanRegionRequest bowtie = Square(survey, 0, 0, 1);
  std::swap(*bowtie.mutable_polygon(1), *bowtie.mutable_polygon(2));
  status = Edits(cluster, Cluster::kOperator)
               ->CleanRegion(cluster.Context(Cluster::kOperator).get(), bowtie, &cleaned);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(absl::StartsWith(status.error_message(), "polygon")) << status.error_message();
  v1::CleanRegionRequest upside_down = Square(survey, 0, 0, 1);
  upside_down.set_z_min(2);
  upside_down.set_z_max(1);
  status = Edits(cluster, Cluster::kOperator)
               ->CleanRegion(cluster.Context(Cluster::kOperator).get(), upside_down, &cleaned);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(absl::StartsWith(status.error_message(), "z_min")) << status.error_message();

  // Relative to the floor: refused until a ground job has run, then drawn on its floor.
  v1::CleanRegionRequest relative = Square(survey, 10, 6, 1);
  relative.set_relative_to_floor(true);
  relative.set_z_max(0.05);
  status = Edits(cluster, Cluster::kOperator)
               ->CleanRegion(cluster.Context(Cluster::kOperator).get(), relative, &cleaned);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_TRUE(absl::StrContains(status.error_message(), "no ground result"))
      << status.error_message();
  const v1::Job ground = RunGround(cluster, survey);
  ASSERT_EQ(ground.state(), v1::SUCCEEDED) << ground.error();
  v1::PreviewCleaningResponse preview;
  status = Edits(cluster, Cluster::kViewer)
               ->PreviewCleaning(cluster.Context(Cluster::kViewer).get(), relative, &preview);
  ASSERT_TRUE(status.ok()) << status.error_message();
  status = Edits(cluster, Cluster::kOperator)
               ->CleanRegion(cluster.Context(Cluster::kOperator).get(), relative, &cleaned);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(cleaned.record().version(), 2);
  EXPECT_EQ(cleaned.record().floor().ground_job_id(), ground.id());
  EXPECT_GT(cleaned.count().points_changed(), 100u) << "the floor of the square";
  EXPECT_EQ(cleaned.count().points_changed(), preview.count().points_changed());

  v1::UndoCleaningRequest undo;
  undo.set_survey_id(survey);
  undo.set_version(1);
  v1::UndoCleaningResponse undone;
  status = Edits(cluster, Cluster::kOperator)
               ->UndoCleaning(cluster.Context(Cluster::kOperator).get(), undo, &undone);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(undone.record().version(), 3);
  EXPECT_TRUE(undone.record().undone());

  v1::ListCleaningsRequest list;
  list.set_survey_id(survey);
  v1::ListCleaningsResponse listed;
  status = Edits(cluster, Cluster::kViewer)
               ->ListCleanings(cluster.Context(Cluster::kViewer).get(), list, &listed);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(listed.records_size(), 2);
  EXPECT_TRUE(listed.records(0).undone());
  EXPECT_FALSE(listed.records(1).undone());
  list.set_history(true);
  status = Edits(cluster, Cluster::kViewer)
               ->ListCleanings(cluster.Context(Cluster::kViewer).get(), list, &listed);
  ASSERT_TRUE(status.ok());
  EXPECT_EQ(listed.records_size(), 3);
  list.set_survey_id("no-such-survey");
  status = Edits(cluster, Cluster::kViewer)
               ->ListCleanings(cluster.Context(Cluster::kViewer).get(), list, &listed);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
}

v1::Job RunExport(Cluster& cluster, const v1::ExportParams& params) {
  v1::SubmitJobRequest request;
  request.set_kind("export");
  request.mutable_params()->PackFrom(params);
  request.set_queue_unserved(true);
  v1::SubmitJobResponse response;
  const grpc::Status submitted =
      cluster.Jobs()->Submit(cluster.Context().get(), request, &response);
  if (!submitted.ok()) {
    v1::Job refused;
    refused.set_state(v1::FAILED);
    refused.set_error(submitted.error_message());
    return refused;
  }
  return cluster.WaitFor(response.job().id(), IsDone, absl::Seconds(120));
}

std::string ResultBlob(const v1::Job& job, const std::string& name) {
  for (const v1::ResultRef& result : job.results()) {
    if (result.name() == name) return result.blob_id();
  }
  ADD_FAILURE() << job.id() << " has no result " << name;
  return "";
}

// Points of a downloaded point-cloud file, by class (0 where the format has none).
std::map<int, uint64_t> PointsByClass(const std::string& bytes, const std::string& name) {
  TempDir dir;
  const std::string path = dir.path() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  std::map<int, uint64_t> classes;
  absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenPointReader(path);
  EXPECT_TRUE(reader.ok()) << reader.status();
  if (!reader.ok()) return classes;
  while (true) {
    absl::StatusOr<std::optional<ScanInfo>> scan = (*reader)->NextScan();
    EXPECT_TRUE(scan.ok()) << scan.status();
    if (!scan.ok() || !scan->has_value()) return classes;
    PointBlock block;
    for (absl::StatusOr<size_t> n = (*reader)->Read(1 << 16, &block); n.ok() && *n > 0;
         n = (*reader)->Read(1 << 16, &block)) {
      for (size_t i = 0; i < *n; ++i) {
        ++classes[block.has(kFieldClassification) ? block.classification[i] : 0];
      }
    }
  }
}

// The thesis's third deliverable through the gateway: the cleaned cloud as a job's result, in
// E57 without the cleaned points, or in LAS with them classified 7.
TEST(CleaningIntegrationTest, TheCleanedCloudIsAJobResult) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("w", {"--services=ingest"}, SCANFORGE_WORKER_BIN);
  const v1::Job ingest = IngestSimulatedHall(cluster);
  ASSERT_EQ(ingest.state(), v1::SUCCEEDED) << ingest.error();
  const v1::IngestReport ingested = Report(cluster, ingest);
  v1::CleanRegionRequest request = Square(ingested.survey_id(), 4, 4, 2);
  request.set_z_max(1.0);
  v1::CleanRegionResponse cleaned;
  grpc::Status status =
      Edits(cluster, Cluster::kOperator)
          ->CleanRegion(cluster.Context(Cluster::kOperator).get(), request, &cleaned);
  ASSERT_TRUE(status.ok()) << status.error_message();
  const uint64_t removed = cleaned.count().points_changed();
  ASSERT_GT(removed, 100u);

  v1::ExportParams params;
  params.set_survey_id(ingested.survey_id());
  const v1::Job exported = RunExport(cluster, params);
  ASSERT_EQ(exported.state(), v1::SUCCEEDED) << exported.error();
  v1::ExportReport report;
  const std::string json = cluster.Download(ResultBlob(exported, "export.json"));
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(json, &report).ok()) << json;
  EXPECT_EQ(report.file(), "cleaned.e57");
  EXPECT_EQ(report.points_left_out(), removed);
  EXPECT_EQ(report.points_written(), ingested.point_count() - removed);
  const std::map<int, uint64_t> e57 =
      PointsByClass(cluster.Download(ResultBlob(exported, "cleaned.e57")), "cleaned.e57");
  uint64_t in_e57 = 0;
  for (const auto& [c, n] : e57) in_e57 += n;
  EXPECT_EQ(in_e57, ingested.point_count() - removed);

  params.set_classify(true);
  const v1::Job classified = RunExport(cluster, params);
  ASSERT_EQ(classified.state(), v1::SUCCEEDED) << classified.error();
  const std::map<int, uint64_t> las =
      PointsByClass(cluster.Download(ResultBlob(classified, "classified.las")), "classified.las");
  uint64_t in_las = 0;
  for (const auto& [c, n] : las) in_las += n;
  EXPECT_EQ(in_las, ingested.point_count());
  EXPECT_EQ(las.count(7) ? las.at(7) : 0, removed);

  // Classes need LAS; an unknown survey is named.
  params.set_format("e57");
  const v1::Job refused = RunExport(cluster, params);
  EXPECT_EQ(refused.state(), v1::FAILED);
  EXPECT_TRUE(absl::StrContains(refused.error(), "classify")) << refused.error();
  v1::ExportParams unknown;
  unknown.set_survey_id("no-such-survey");
  const v1::Job missing = RunExport(cluster, unknown);
  EXPECT_EQ(missing.state(), v1::FAILED);
  EXPECT_TRUE(absl::StrContains(missing.error(), "no-such-survey")) << missing.error();
}

}  // namespace
}  // namespace scanforge
