// Real gateway (and the real scanforge-worker) on loopback: authentication and roles, health,
// upload limits and integrity, and the checksum service end to end.
#include <google/protobuf/util/json_util.h>

#include "absl/strings/match.h"
#include "common/util/sha256.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "gtest/gtest.h"
#include "scanforge/v1/checksum.pb.h"
#include "tests/integration/cluster.h"

namespace scanforge {
namespace {

grpc::StatusCode SubmitAs(Cluster& cluster, const std::string& token) {
  v1::SubmitJobRequest request;
  request.set_kind("test.steps");
  request.set_queue_unserved(true);  // no worker: only access is under test
  v1::SubmitJobResponse response;
  return cluster.Jobs(token)->Submit(cluster.Context(token).get(), request, &response).error_code();
}

// Uploads `data` declaring `size` and `sha`; returns the status and fills `info`.
grpc::Status Upload(Cluster& cluster, const std::string& data, int64_t size, const std::string& sha,
                    v1::BlobInfo* info, const std::string& token = Cluster::kOperator) {
  auto context = cluster.Context(token);
  auto writer = cluster.Data(token)->Upload(context.get(), info);
  v1::UploadRequest header;
  header.mutable_header()->set_name("scan.ptx");
  header.mutable_header()->set_size_bytes(size);
  header.mutable_header()->set_sha256_hex(sha);
  writer->Write(header);
  for (size_t at = 0; at < data.size(); at += 256 << 10) {
    v1::UploadRequest chunk;
    chunk.set_chunk(data.substr(at, 256 << 10));
    if (!writer->Write(chunk)) break;
  }
  writer->WritesDone();
  return writer->Finish();
}

int CountBlobs(Cluster& cluster) {
  v1::ListBlobsRequest request;
  v1::ListBlobsResponse response;
  EXPECT_TRUE(cluster.Data(Cluster::kViewer)
                  ->ListBlobs(cluster.Context(Cluster::kViewer).get(), request, &response)
                  .ok());
  return response.blobs_size();
}

TEST(AccessIntegrationTest, TokensAndRolesAreEnforced) {
  Cluster cluster;
  cluster.StartGateway();
  EXPECT_EQ(SubmitAs(cluster, ""), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(SubmitAs(cluster, "not-a-token-0123456789"), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(SubmitAs(cluster, Cluster::kViewer), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(SubmitAs(cluster, Cluster::kWorker), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(SubmitAs(cluster, Cluster::kOperator), grpc::StatusCode::OK);

  v1::LeaseRequest lease;
  lease.set_worker_id("intruder");
  lease.add_kinds("test.steps");
  v1::LeaseResponse leased;
  EXPECT_EQ(cluster.Workers(Cluster::kOperator)
                ->Lease(cluster.Context(Cluster::kOperator).get(), lease, &leased)
                .error_code(),
            grpc::StatusCode::PERMISSION_DENIED);
  v1::StoreGetRequest get;
  get.set_family(v1::SURVEYS);
  v1::StoreGetResponse got;
  EXPECT_EQ(cluster.Stores(Cluster::kViewer)
                ->Get(cluster.Context(Cluster::kViewer).get(), get, &got)
                .error_code(),
            grpc::StatusCode::PERMISSION_DENIED);

  v1::ListJobsRequest list;
  v1::ListJobsResponse jobs;
  EXPECT_TRUE(cluster.Jobs(Cluster::kViewer)
                  ->List(cluster.Context(Cluster::kViewer).get(), list, &jobs)
                  .ok());
  EXPECT_EQ(jobs.jobs_size(), 1);

  // Probes need no token.
  auto health = grpc::health::v1::Health::NewStub(cluster.Channel("").channel());
  grpc::health::v1::HealthCheckRequest check;
  grpc::health::v1::HealthCheckResponse serving;
  ASSERT_TRUE(health->Check(cluster.Context("").get(), check, &serving).ok());
  EXPECT_EQ(serving.status(), grpc::health::v1::HealthCheckResponse::SERVING);
}

TEST(AccessIntegrationTest, OversizedAndCorruptUploadsStoreNothing) {
  Cluster cluster;
  cluster.StartGateway({"--max_upload_bytes=1048576"});
  const std::string data(600'000, 'p');
  const std::string sha = Sha256::HexOf(data);
  v1::BlobInfo info;

  grpc::Status declared_too_big = Upload(cluster, std::string(1'100'000, 'p'), 1'100'000,
                                         Sha256::HexOf(std::string(1'100'000, 'p')), &info);
  EXPECT_EQ(declared_too_big.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  grpc::Status longer_than_declared = Upload(cluster, data + data, 600'000, sha, &info);
  EXPECT_EQ(longer_than_declared.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  grpc::Status shorter_than_declared = Upload(cluster, data, 700'000, sha, &info);
  EXPECT_EQ(shorter_than_declared.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  std::string corrupt = data;
  corrupt[12345] ^= 1;
  grpc::Status wrong_digest = Upload(cluster, corrupt, 600'000, sha, &info);
  EXPECT_EQ(wrong_digest.error_code(), grpc::StatusCode::DATA_LOSS);
  EXPECT_TRUE(absl::StrContains(wrong_digest.error_message(), sha));
  grpc::Status no_digest = Upload(cluster, data, 600'000, "", &info);
  EXPECT_EQ(no_digest.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  grpc::Status viewer = Upload(cluster, data, 600'000, sha, &info, Cluster::kViewer);
  EXPECT_EQ(viewer.error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(CountBlobs(cluster), 0);

  ASSERT_TRUE(Upload(cluster, data, 600'000, sha, &info).ok());
  EXPECT_EQ(info.size_bytes(), 600'000);
  EXPECT_EQ(info.sha256_hex(), sha);
  EXPECT_EQ(CountBlobs(cluster), 1);
}

TEST(AccessIntegrationTest, ServesTlsWithTheGivenCertificate) {
  Cluster cluster;
  const std::string cert = cluster.dir() + "/cert.pem", key = cluster.dir() + "/key.pem";
  const std::string openssl =
      "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost "
      "-addext subjectAltName=DNS:localhost,IP:127.0.0.1 -keyout " +
      key + " -out " + cert + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(openssl.c_str()), 0) << "openssl could not make a test certificate";
  cluster.StartGateway({"--tls_cert=" + cert, "--tls_key=" + key});

  v1::ListJobsRequest list;
  v1::ListJobsResponse jobs;
  absl::StatusOr<GatewayChannel> tls =
      GatewayChannel::Open(ChannelOptions{cluster.target(), cert, Cluster::kViewer});
  ASSERT_TRUE(tls.ok()) << tls.status();
  auto secure = v1::JobService::NewStub(tls->channel());
  EXPECT_TRUE(secure->List(cluster.Context(Cluster::kViewer).get(), list, &jobs).ok());
  // A plaintext client cannot talk to it.
  EXPECT_EQ(cluster.Jobs(Cluster::kViewer)
                ->List(cluster.Context(Cluster::kViewer, absl::Seconds(3)).get(), list, &jobs)
                .error_code(),
            grpc::StatusCode::UNAVAILABLE);
}

TEST(AccessIntegrationTest, ChecksumServiceVerifiesUploadsEndToEnd) {
  Cluster cluster;
  cluster.StartGateway();
  cluster.StartWorker("real", {"--services=checksum"}, SCANFORGE_WORKER_BIN);
  std::string data(3 << 20, '\0');
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<char>(i * 7919 >> 3);
  v1::BlobInfo uploaded;
  ASSERT_TRUE(
      Upload(cluster, data, static_cast<int64_t>(data.size()), Sha256::HexOf(data), &uploaded)
          .ok());

  v1::ChecksumParams params;
  params.add_blob_ids(uploaded.id());
  params.add_blob_ids("bmissing");
  v1::SubmitJobRequest request;
  request.set_kind("checksum");
  request.mutable_params()->PackFrom(params);
  request.set_queue_unserved(true);  // the worker may not have announced itself yet
  v1::SubmitJobResponse submitted;
  ASSERT_TRUE(cluster.Jobs()->Submit(cluster.Context().get(), request, &submitted).ok());
  v1::Job done = cluster.WaitFor(submitted.job().id(), IsDone);
  ASSERT_EQ(done.state(), v1::SUCCEEDED) << done.error();
  ASSERT_EQ(done.results_size(), 1);
  EXPECT_EQ(done.results(0).name(), "checksum.json");
  EXPECT_EQ(done.results(0).media_type(), "application/json");

  v1::DownloadRequest download;
  download.set_blob_id(done.results(0).blob_id());
  auto context = cluster.Context(Cluster::kViewer);
  auto reader = cluster.Data(Cluster::kViewer)->Download(context.get(), download);
  std::string json;
  v1::DownloadChunk chunk;
  while (reader->Read(&chunk)) json += chunk.data();
  ASSERT_TRUE(reader->Finish().ok());
  v1::ChecksumReport report;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(json, &report).ok()) << json;
  ASSERT_EQ(report.blobs_size(), 2);
  EXPECT_TRUE(report.blobs(0).ok());
  EXPECT_EQ(report.blobs(0).read_sha256(), Sha256::HexOf(data));
  EXPECT_EQ(report.blobs(0).size_bytes(), static_cast<int64_t>(data.size()));
  EXPECT_FALSE(report.blobs(1).ok());
  EXPECT_TRUE(absl::StrContains(report.blobs(1).error(), "bmissing"));
  EXPECT_FALSE(report.all_ok());
  EXPECT_EQ(report.bytes_read(), static_cast<int64_t>(data.size()));
}

}  // namespace
}  // namespace scanforge
