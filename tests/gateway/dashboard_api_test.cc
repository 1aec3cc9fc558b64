// The dashboard's JSON API on a real gateway and HTTP port: the gRPC services' tokens and
// roles (401, 403), sessions and their CSRF token, params checked as the job reads them with
// the field named, and uploads that resume after a cut.
#include <fstream>
#include <memory>
#include <string>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/util/sha256.h"
#include "gateway/gateway.h"
#include "gateway/http/dashboard.h"
#include "google/protobuf/struct.pb.h"
#include "google/protobuf/util/json_util.h"
#include "gtest/gtest.h"
#include "services/all_services.h"
#include "tests/testing/temp_dir.h"

// After Eigen (through gateway.h): what httplib.h pulls in breaks Eigen's declarations.
#include <httplib.h>  // NOLINT(build/include_order)

namespace scanforge {
namespace {

constexpr char kOperator[] = "operator-token-0123456789";
constexpr char kViewer[] = "viewer-token-0123456789";

google::protobuf::Struct Json(const std::string& text) {
  google::protobuf::Struct json;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(text, &json).ok()) << text;
  return json;
}

std::string Field(const httplib::Result& result, const std::string& name) {
  if (!result) return "(no reply)";
  const google::protobuf::Struct json = Json(result->body);
  auto it = json.fields().find(name);
  if (it == json.fields().end()) return "";
  if (it->second.has_number_value()) return absl::StrCat(it->second.number_value());
  return it->second.string_value();
}

httplib::Headers Bearer(const std::string& token) {
  return {{"Authorization", absl::StrCat("Bearer ", token)}};
}

class DashboardApiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_.path() + "/tokens")
        << "operator " << kOperator << "\nviewer " << kViewer << "\n";
    GatewayOptions options;
    options.listen = "127.0.0.1:0";
    options.data_dir = dir_.path() + "/data";
    options.tokens_file = dir_.path() + "/tokens";
    options.queue.known_kinds = AllServices().kinds();
    absl::StatusOr<std::unique_ptr<Gateway>> gateway = Gateway::Start(options);
    ASSERT_TRUE(gateway.ok()) << gateway.status();
    gateway_ = *std::move(gateway);
    http::DashboardOptions dashboard_options;
    dashboard_options.http_listen = "127.0.0.1:0";
    absl::StatusOr<std::unique_ptr<http::Dashboard>> dashboard =
        http::Dashboard::Start(gateway_.get(), dashboard_options);
    ASSERT_TRUE(dashboard.ok()) << dashboard.status();
    dashboard_ = *std::move(dashboard);
    client_ = std::make_unique<httplib::Client>("127.0.0.1", dashboard_->port());
  }

  void TearDown() override {
    if (dashboard_ != nullptr) dashboard_->Shutdown();
    if (gateway_ != nullptr) gateway_->Shutdown();
  }

  // Signs in with `token`; returns the Cookie header and sets csrf_.
  std::string SignIn(const std::string& token) {
    httplib::Result result = client_->Post(
        "/api/session", absl::StrCat("{\"token\": \"", token, "\"}"), "application/json");
    EXPECT_TRUE(result && result->status == 200) << (result ? result->body : "no reply");
    if (!result) return "";
    csrf_ = Field(result, "csrf_token");
    std::string cookie = result->get_header_value("Set-Cookie");
    EXPECT_TRUE(absl::StrContains(cookie, "HttpOnly")) << cookie;
    EXPECT_TRUE(absl::StrContains(cookie, "SameSite=Strict")) << cookie;
    return cookie.substr(0, cookie.find(';'));
  }

  TempDir dir_;
  std::unique_ptr<Gateway> gateway_;
  std::unique_ptr<http::Dashboard> dashboard_;
  std::unique_ptr<httplib::Client> client_;
  std::string csrf_;
};

TEST_F(DashboardApiTest, CallsWithoutAValidTokenAre401) {
  httplib::Result none = client_->Get("/api/jobs");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 401);
  httplib::Result wrong = client_->Get("/api/jobs", Bearer("not-a-token"));
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 401);
  httplib::Result sign_in =
      client_->Post("/api/session", "{\"token\": \"not-a-token\"}", "application/json");
  ASSERT_TRUE(sign_in);
  EXPECT_EQ(sign_in->status, 401);
  httplib::Result viewer = client_->Get("/api/jobs", Bearer(kViewer));
  ASSERT_TRUE(viewer);
  EXPECT_EQ(viewer->status, 200) << viewer->body;
  // The pages themselves hold no data and need no token.
  httplib::Result page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
}

TEST_F(DashboardApiTest, AViewerMayNotSubmitOrUpload) {
  httplib::Result submit =
      client_->Post("/api/jobs", Bearer(kViewer), "{\"kind\": \"ground\"}", "application/json");
  ASSERT_TRUE(submit);
  EXPECT_EQ(submit->status, 403) << submit->body;
  const std::string cookie = SignIn(kViewer);
  httplib::Result upload = client_->Post(
      "/api/uploads", {{"Cookie", cookie}, {"X-CSRF-Token", csrf_}},
      "{\"name\": \"a.xyz\", \"size_bytes\": 1, \"sha256_hex\": \"00\"}", "application/json");
  ASSERT_TRUE(upload);
  EXPECT_EQ(upload->status, 403) << upload->body;
}

TEST_F(DashboardApiTest, ASessionWritesOnlyWithItsCsrfToken) {
  const std::string cookie = SignIn(kOperator);
  const std::string body = "{\"kind\": \"ground\", \"queue_unserved\": true}";
  httplib::Result without =
      client_->Post("/api/jobs", {{"Cookie", cookie}}, body, "application/json");
  ASSERT_TRUE(without);
  EXPECT_EQ(without->status, 403) << without->body;
  EXPECT_TRUE(absl::StrContains(without->body, "X-CSRF-Token")) << without->body;
  httplib::Result wrong = client_->Post("/api/jobs", {{"Cookie", cookie}, {"X-CSRF-Token", "0123"}},
                                        body, "application/json");
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 403) << wrong->body;
  httplib::Result with = client_->Post("/api/jobs", {{"Cookie", cookie}, {"X-CSRF-Token", csrf_}},
                                       body, "application/json");
  ASSERT_TRUE(with);
  EXPECT_EQ(with->status, 200) << with->body;
  // Reads need no CSRF token; a signed-out session is no session.
  httplib::Result read = client_->Get("/api/jobs", {{"Cookie", cookie}});
  ASSERT_TRUE(read);
  EXPECT_EQ(read->status, 200);
  client_->Delete("/api/session", {{"Cookie", cookie}});
  httplib::Result after = client_->Get("/api/jobs", {{"Cookie", cookie}});
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 401);
}

TEST_F(DashboardApiTest, AJobIsCancelledAndRetried) {
  httplib::Result submit =
      client_->Post("/api/jobs", Bearer(kOperator),
                    "{\"kind\": \"checksum\", \"queue_unserved\": true}", "application/json");
  ASSERT_TRUE(submit && submit->status == 200) << (submit ? submit->body : "no reply");
  const google::protobuf::Struct job = Json(submit->body).fields().at("job").struct_value();
  const std::string id = job.fields().at("id").string_value();
  httplib::Result early = client_->Post(absl::StrCat("/api/jobs/", id, "/retry"), Bearer(kOperator),
                                        "", "application/json");
  ASSERT_TRUE(early);
  EXPECT_EQ(early->status, 409) << early->body;  // only finished jobs are retried
  httplib::Result cancel = client_->Post(absl::StrCat("/api/jobs/", id, "/cancel"),
                                         Bearer(kOperator), "", "application/json");
  ASSERT_TRUE(cancel);
  EXPECT_EQ(Field(cancel, "state"), "CANCELLED") << cancel->body;
  httplib::Result retry = client_->Post(absl::StrCat("/api/jobs/", id, "/retry"), Bearer(kOperator),
                                        "{\"queue_unserved\": true}", "application/json");
  ASSERT_TRUE(retry && retry->status == 200) << (retry ? retry->body : "no reply");
  const google::protobuf::Struct reply = Json(retry->body);
  const auto& again = reply.fields().at("job").struct_value().fields();
  EXPECT_NE(again.at("id").string_value(), id);
  EXPECT_EQ(again.at("kind").string_value(), "checksum");
  EXPECT_EQ(again.at("state").string_value(), "QUEUED");
  httplib::Result get = client_->Get(absl::StrCat("/api/jobs/", id), Bearer(kViewer));
  ASSERT_TRUE(get);
  EXPECT_EQ(Field(get, "state"), "CANCELLED");
}

TEST_F(DashboardApiTest, TheEventsOfAJobEndWithItsOutcome) {
  httplib::Result submit =
      client_->Post("/api/jobs", Bearer(kOperator),
                    "{\"kind\": \"checksum\", \"queue_unserved\": true}", "application/json");
  ASSERT_TRUE(submit && submit->status == 200) << (submit ? submit->body : "no reply");
  const google::protobuf::Struct reply = Json(submit->body);
  const std::string id = reply.fields().at("job").struct_value().fields().at("id").string_value();
  client_->Post(absl::StrCat("/api/jobs/", id, "/cancel"), Bearer(kOperator), "",
                "application/json");
  // A watch of a finished job is its state, and the stream ends, as JobService.Watch does.
  httplib::Result events = client_->Get(absl::StrCat("/api/events?job_id=", id), Bearer(kViewer));
  ASSERT_TRUE(events);
  EXPECT_EQ(events->status, 200);
  EXPECT_EQ(events->get_header_value("Content-Type"), "text/event-stream");
  EXPECT_TRUE(absl::StartsWith(events->body, "event: job\ndata: {")) << events->body;
  EXPECT_TRUE(absl::StrContains(events->body, "\"state\":\"CANCELLED\"")) << events->body;
  httplib::Result anonymous = client_->Get(absl::StrCat("/api/events?job_id=", id));
  ASSERT_TRUE(anonymous);
  EXPECT_EQ(anonymous->status, 401);
}

TEST_F(DashboardApiTest, ThePipelineChainsItsJobsOnTheSurveyTheIngestMakes) {
  const std::string data = "0 0 0\n1 0 0\n0 1 0\n";
  Sha256 hash;
  hash.Update(data);
  httplib::Result open =
      client_->Post("/api/uploads", Bearer(kOperator),
                    absl::StrCat("{\"name\": \"hall.xyz\", \"size_bytes\": ", data.size(),
                                 ", \"sha256_hex\": \"", hash.FinishHex(), "\"}"),
                    "application/json");
  ASSERT_TRUE(open && open->status == 200);
  httplib::Result put =
      client_->Put(absl::StrCat("/api/uploads/", Field(open, "upload_id"), "?offset=0"),
                   Bearer(kOperator), data, "application/octet-stream");
  ASSERT_TRUE(put && put->status == 200);
  const google::protobuf::Struct stored = Json(put->body);
  const std::string blob =
      stored.fields().at("blob").struct_value().fields().at("id").string_value();

  httplib::Result bad = client_->Post(
      "/api/pipeline", Bearer(kOperator),
      absl::StrCat("{\"blob_ids\": [\"", blob,
                   "\"], \"deliverables\": [\"ground\", \"floorplan\"], ",
                   "\"params\": {\"floorplan\": {\"threads\": 1000}}, \"queue_unserved\": true}"),
      "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400) << bad->body;
  EXPECT_EQ(Field(bad, "field"), "params.floorplan.threads") << bad->body;

  httplib::Result pipeline =
      client_->Post("/api/pipeline", Bearer(kOperator),
                    absl::StrCat("{\"blob_ids\": [\"", blob,
                                 "\"], \"deliverables\": [\"floorplan\", \"ground\"], ",
                                 "\"params\": {\"floorplan\": {\"height_limits\": [0.1, 2.5]}}, ",
                                 "\"queue_unserved\": true}"),
                    "application/json");
  ASSERT_TRUE(pipeline && pipeline->status == 200) << (pipeline ? pipeline->body : "no reply");
  const google::protobuf::Struct result = Json(pipeline->body);
  const std::string survey = result.fields().at("survey_id").string_value();
  const auto& jobs = result.fields().at("jobs").list_value().values();
  ASSERT_EQ(jobs.size(), 3);
  auto field = [&](int i, const std::string& name) -> const google::protobuf::Value& {
    return jobs[i].struct_value().fields().at(name);
  };
  EXPECT_EQ(field(0, "kind").string_value(), "ingest");
  EXPECT_EQ(field(1, "kind").string_value(), "ground");
  EXPECT_EQ(field(2, "kind").string_value(), "floorplan");
  // Ground after the ingest; the floor plan after both.
  ASSERT_EQ(field(1, "depends_on").list_value().values_size(), 1);
  EXPECT_EQ(field(1, "depends_on").list_value().values(0).string_value(),
            field(0, "id").string_value());
  ASSERT_EQ(field(2, "depends_on").list_value().values_size(), 2);
  EXPECT_EQ(field(2, "depends_on").list_value().values(1).string_value(),
            field(1, "id").string_value());
  EXPECT_EQ(field(1, "survey_id").string_value(), survey);
  EXPECT_EQ(field(2, "params").struct_value().fields().at("survey_id").string_value(), survey);
}

TEST_F(DashboardApiTest, BadParamsAreRefusedNamingTheField) {
  // Out of range, as the floor plan job reads its params.
  httplib::Result range = client_->Post(
      "/api/jobs", Bearer(kOperator),
      "{\"kind\": \"floorplan\", \"params\": {\"survey_id\": \"s1\", \"threads\": 1000}}",
      "application/json");
  ASSERT_TRUE(range);
  EXPECT_EQ(range->status, 400) << range->body;
  EXPECT_EQ(Field(range, "field"), "params.threads") << range->body;
  // Not a number at all.
  httplib::Result type = client_->Post(
      "/api/jobs", Bearer(kOperator),
      "{\"kind\": \"floorplan\", \"params\": {\"voxel_size\": \"fine\"}}", "application/json");
  ASSERT_TRUE(type);
  EXPECT_EQ(type->status, 400) << type->body;
  EXPECT_EQ(Field(type, "field"), "params.voxel_size") << type->body;
  // No such param.
  httplib::Result unknown = client_->Post(
      "/api/jobs", Bearer(kOperator), "{\"kind\": \"ground\", \"params\": {\"no_such_param\": 1}}",
      "application/json");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 400) << unknown->body;
  EXPECT_TRUE(absl::StrContains(unknown->body, "no_such_param")) << unknown->body;
}

TEST_F(DashboardApiTest, AnUploadCutInTheMiddleResumes) {
  std::string data;
  for (int i = 0; i < 3000; ++i) absl::StrAppend(&data, i, " ", i * 2, " ", i % 7, "\n");
  Sha256 hash;
  hash.Update(data);
  const std::string sha = hash.FinishHex();
  const std::string header = absl::StrCat("{\"name\": \"cloud.xyz\", \"size_bytes\": ", data.size(),
                                          ", \"sha256_hex\": \"", sha, "\"}");
  httplib::Result open =
      client_->Post("/api/uploads", Bearer(kOperator), header, "application/json");
  ASSERT_TRUE(open && open->status == 200) << (open ? open->body : "no reply");
  const std::string id = Field(open, "upload_id");
  const std::string path = absl::StrCat("/api/uploads/", id);
  const size_t half = data.size() / 2;
  httplib::Result first = client_->Put(absl::StrCat(path, "?offset=0"), Bearer(kOperator),
                                       data.substr(0, half), "application/octet-stream");
  ASSERT_TRUE(first && first->status == 200) << (first ? first->body : "no reply");

  // The connection drops; the browser, which lost track, opens the same file again and is
  // given the same upload, with the bytes the gateway has.
  httplib::Result again =
      client_->Post("/api/uploads", Bearer(kOperator), header, "application/json");
  ASSERT_TRUE(again);
  EXPECT_EQ(Field(again, "upload_id"), id);
  EXPECT_EQ(Field(again, "received"), absl::StrCat(half));
  // Bytes past what it has are refused, naming where to go on from.
  httplib::Result gap = client_->Put(absl::StrCat(path, "?offset=", half + 10), Bearer(kOperator),
                                     data.substr(half + 10), "application/octet-stream");
  ASSERT_TRUE(gap);
  EXPECT_EQ(gap->status, 409) << gap->body;
  EXPECT_TRUE(absl::StrContains(gap->body, absl::StrCat(half, " bytes"))) << gap->body;
  // A chunk sent again overlaps what it has: only the new bytes count.
  httplib::Result rest = client_->Put(absl::StrCat(path, "?offset=", half - 100), Bearer(kOperator),
                                      data.substr(half - 100), "application/octet-stream");
  ASSERT_TRUE(rest && rest->status == 200) << (rest ? rest->body : "no reply");
  const google::protobuf::Struct done = Json(rest->body);
  ASSERT_TRUE(done.fields().at("blob").has_struct_value()) << rest->body;
  const auto& blob = done.fields().at("blob").struct_value().fields();
  EXPECT_EQ(blob.at("sha256_hex").string_value(), sha);

  httplib::Result download = client_->Get(
      absl::StrCat("/api/blobs/", blob.at("id").string_value(), "/content"), Bearer(kViewer));
  ASSERT_TRUE(download);
  EXPECT_EQ(download->status, 200);
  EXPECT_EQ(download->body, data);
}

TEST_F(DashboardApiTest, AnUploadWhoseBytesDifferFromItsDigestIsRefused) {
  const std::string data = "1 2 3\n4 5 6\n";
  const std::string header = absl::StrCat("{\"name\": \"bad.xyz\", \"size_bytes\": ", data.size(),
                                          ", \"sha256_hex\": \"", std::string(64, 'a'), "\"}");
  httplib::Result open =
      client_->Post("/api/uploads", Bearer(kOperator), header, "application/json");
  ASSERT_TRUE(open && open->status == 200) << (open ? open->body : "no reply");
  httplib::Result put =
      client_->Put(absl::StrCat("/api/uploads/", Field(open, "upload_id"), "?offset=0"),
                   Bearer(kOperator), data, "application/octet-stream");
  ASSERT_TRUE(put);
  EXPECT_EQ(put->status, 422) << put->body;
  EXPECT_TRUE(absl::StrContains(put->body, "sha256")) << put->body;
}

}  // namespace
}  // namespace scanforge
