// The CollisionService through a standalone gateway: the calls are forwarded to a real
// scanforge-worker that serves `collision` on its --rpc_listen address, and give the same
// events as the offline command on the same simulated survey. Without such a worker: UNAVAILABLE.
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <cstdlib>
#include <set>
#include <tuple>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/util/file.h"
#include "gtest/gtest.h"
#include "scanforge/v1/collision.grpc.pb.h"
#include "scanforge/v1/ground.pb.h"
#include "scanforge/v1/ingest.pb.h"
#include "tests/integration/cluster.h"

namespace scanforge {
namespace {

// (pose, kind, zone or part) of every event: what the offline result and the RPCs must agree on.
using EventKey = std::tuple<int64_t, std::string, std::string>;

std::string Source(const std::string& path) {
  absl::StatusOr<std::string> text =
      ReadFileToString(absl::StrCat(SCANFORGE_SOURCE_DIR, "/", path), path);
  EXPECT_TRUE(text.ok()) << text.status();
  return text.ok() ? *text : "";
}

// `survey_id`: the survey whose results the job's are (the RPCs find its ground result by it).
v1::Job RunJob(Cluster& cluster, const std::string& kind, const google::protobuf::Message& params,
               const std::string& survey_id = "") {
  v1::SubmitJobRequest request;
  request.set_kind(kind);
  request.set_survey_id(survey_id);
  request.mutable_params()->PackFrom(params);
  request.set_queue_unserved(true);  // the worker may not have announced itself yet
  v1::SubmitJobResponse response;
  EXPECT_TRUE(cluster.Jobs()->Submit(cluster.Context().get(), request, &response).ok());
  return cluster.WaitFor(response.job().id(), IsDone, absl::Seconds(120));
}

// The simulated hall ingested and its ground computed through the worker; returns the survey.
std::string PrepareSurvey(Cluster& cluster, const std::string& e57) {
  absl::StatusOr<std::string> data = ReadFileToString(e57, "simulated survey");
  EXPECT_TRUE(data.ok());
  v1::IngestParams ingest;
  ingest.add_blob_ids(cluster.Upload("points.e57", *data));
  const v1::Job ingested = RunJob(cluster, "ingest", ingest);
  EXPECT_EQ(ingested.state(), v1::SUCCEEDED) << ingested.error();
  const std::string json = cluster.Download(ingested.results(0).blob_id());
  v1::IngestReport report;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(json, &report).ok()) << json;
  v1::GroundParams ground;
  ground.set_survey_id(report.survey_id());
  ground.set_skip_classified_las(true);
  const v1::Job segmented = RunJob(cluster, "ground", ground, report.survey_id());
  EXPECT_EQ(segmented.state(), v1::SUCCEEDED) << segmented.error();
  return report.survey_id();
}

// The offline command's events on the same points (its own ingest and ground, with the defaults
// the jobs used).
std::set<EventKey> OfflineEvents(const std::string& dir, const std::string& e57, int64_t* poses) {
  const std::string out = dir + "/offline";
  const std::string command =
      absl::StrCat(SCANFORGE_CLI_BIN, " collision --input=", e57, " --data_dir=", dir,
                   "/offline-data", " --vehicle=", SCANFORGE_SOURCE_DIR,
                   "/examples/cad_plugin/vehicle.json --path=", SCANFORGE_SOURCE_DIR,
                   "/examples/cad_plugin/path.json --out=", out, " 2>/dev/null");
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  absl::StatusOr<std::string> json = ReadFileToString(out + "/collisions.json", "collisions");
  EXPECT_TRUE(json.ok());
  google::protobuf::Struct document;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(json.ok() ? *json : "", &document).ok());
  std::set<EventKey> events;
  for (const auto& value : document.fields().at("events").list_value().values()) {
    const auto& event = value.struct_value().fields();
    const std::string kind = event.at("kind").string_value();
    const std::string name = event.at(kind == "safety_zone" ? "zone" : "part").string_value();
    events.insert({static_cast<int64_t>(event.at("pose").number_value()), kind, name});
  }
  *poses = static_cast<int64_t>(document.fields().at("poses").list_value().values_size());
  return events;
}

void AddEvents(const google::protobuf::RepeatedPtrField<v1::CollisionEventReport>& reports,
               std::set<EventKey>* events) {
  for (const v1::CollisionEventReport& e : reports) {
    events->insert({e.pose(), e.kind(), e.kind() == "safety_zone" ? e.zone() : e.part()});
  }
}

v1::CollisionParams Params(const std::string& survey_id) {
  v1::CollisionParams params;
  params.set_survey_id(survey_id);
  params.set_vehicle(Source("examples/cad_plugin/vehicle.json"));
  params.set_path(Source("examples/cad_plugin/path.json"));
  return params;
}

std::unique_ptr<v1::CollisionService::Stub> Collision(const Cluster& cluster,
                                                      const std::string& token) {
  return v1::CollisionService::NewStub(cluster.Channel(token).channel());
}

TEST(CollisionIntegrationTest, ForwardedToAWorkerTheCallsMatchTheOfflineResult) {
  Cluster cluster;
  cluster.StartGateway();
  v1::CheckPathRequest request;
  *request.mutable_params() = Params("no-survey-yet");
  v1::CheckPathResponse response;
  // No worker serves collision yet: the gateway says so.
  grpc::Status status =
      Collision(cluster, Cluster::kViewer)
          ->CheckPath(cluster.Context(Cluster::kViewer).get(), request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_TRUE(absl::StrContains(status.error_message(), "no live worker serves 'collision'"))
      << status.error_message();

  // A worker without --rpc_listen serves the kind but cannot answer the calls.
  cluster.StartWorker("jobs-only", {"--services=ingest,ground,collision"}, SCANFORGE_WORKER_BIN);
  ASSERT_TRUE(cluster.WaitForKind("collision"));
  status = Collision(cluster, Cluster::kViewer)
               ->CheckPath(cluster.Context(Cluster::kViewer).get(), request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_TRUE(absl::StrContains(status.error_message(), "without --rpc_listen"))
      << status.error_message();
  cluster.worker("jobs-only").Signal(SIGKILL);

  cluster.StartWorker("w", {"--services=ingest,ground,collision", "--rpc_listen=127.0.0.1:0"},
                      SCANFORGE_WORKER_BIN);
  const std::string sim = cluster.dir() + "/sim";
  const std::string simulate = absl::StrCat(
      SCANFORGE_CLI_BIN, " simulate --out=", sim,
      " --hall=16x10 --layout=empty --ramp_rise=0 --step_mrad=3 --format=e57 >/dev/null 2>&1");
  ASSERT_EQ(std::system(simulate.c_str()), 0) << simulate;
  const std::string survey_id = PrepareSurvey(cluster, sim + "/points.e57");
  int64_t offline_poses = 0;
  const std::set<EventKey> offline =
      OfflineEvents(cluster.dir(), sim + "/points.e57", &offline_poses);
  ASSERT_FALSE(offline.empty()) << "the path drives into the west wall";

  // Unauthenticated calls stop at the gateway; the viewer role may call.
  *request.mutable_params() = Params(survey_id);
  status = Collision(cluster, "")->CheckPath(cluster.Context("").get(), request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED) << status.error_message();
  status = Collision(cluster, Cluster::kViewer)
               ->CheckPath(cluster.Context(Cluster::kViewer, absl::Seconds(60)).get(), request,
                           &response);
  ASSERT_TRUE(status.ok()) << status.error_message() << "\n" << cluster.ReadLog(cluster.gateway());
  std::set<EventKey> unary;
  AddEvents(response.events(), &unary);
  EXPECT_EQ(unary, offline);
  EXPECT_EQ(response.poses_size(), offline_poses);
  EXPECT_EQ(response.summary().poses(), offline_poses);

  // The stream: every pose once, in path order, with the same events.
  auto context = cluster.Context(Cluster::kViewer, absl::Seconds(60));
  auto stream = Collision(cluster, Cluster::kViewer)->StreamPath(context.get(), request);
  std::set<EventKey> streamed;
  int64_t next = 0;
  v1::PoseCheckResult result;
  while (stream->Read(&result)) {
    EXPECT_EQ(result.pose().index(), next++);
    AddEvents(result.events(), &streamed);
  }
  status = stream->Finish();
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(next, offline_poses);
  EXPECT_EQ(streamed, offline);

  // Poses streamed both ways: the results come back in order.
  context = cluster.Context(Cluster::kViewer, absl::Seconds(60));
  auto poses = Collision(cluster, Cluster::kViewer)->CheckPoses(context.get());
  v1::CheckPosesRequest setup;
  *setup.mutable_setup()->mutable_params() = Params(survey_id);
  v1::Region* region = setup.mutable_setup()->mutable_region();
  region->set_min_x(1);
  region->set_min_y(3);
  region->set_max_x(9);
  region->set_max_y(6);
  ASSERT_TRUE(poses->Write(setup));
  for (int i = 0; i < 5; ++i) {
    v1::CheckPosesRequest pose;
    pose.mutable_pose()->set_x(8 - i);
    pose.mutable_pose()->set_y(4);
    pose.mutable_pose()->set_heading_rad(3.14159265358979);
    ASSERT_TRUE(poses->Write(pose));
    ASSERT_TRUE(poses->Read(&result));
    EXPECT_EQ(result.pose().index(), i);
  }
  poses->WritesDone();
  EXPECT_FALSE(poses->Read(&result));
  status = poses->Finish();
  EXPECT_TRUE(status.ok()) << status.error_message();

  // A stream cancelled by the client ends as CANCELLED, and the worker still answers after.
  context = cluster.Context(Cluster::kViewer, absl::Seconds(60));
  stream = Collision(cluster, Cluster::kViewer)->StreamPath(context.get(), request);
  ASSERT_TRUE(stream->Read(&result));
  context->TryCancel();
  while (stream->Read(&result)) {
  }
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  v1::LoadEnvironmentRequest load;
  *load.mutable_params() = Params(survey_id);
  *load.mutable_region() = *region;
  v1::LoadEnvironmentResponse loaded;
  status = Collision(cluster, Cluster::kViewer)
               ->LoadEnvironment(cluster.Context(Cluster::kViewer, absl::Seconds(60)).get(), load,
                                 &loaded);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_GT(loaded.corridor_points(), 0);
}

}  // namespace
}  // namespace scanforge
