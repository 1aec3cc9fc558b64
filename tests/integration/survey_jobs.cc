#include "tests/integration/survey_jobs.h"

#include <google/protobuf/util/json_util.h>

#include <cstdlib>

#include "absl/strings/str_cat.h"
#include "common/util/file.h"
#include "common/util/sha256.h"
#include "gtest/gtest.h"

namespace scanforge {

std::string Upload(Cluster& cluster, const std::string& name, const std::string& data) {
  v1::BlobInfo info;
  auto context = cluster.Context();
  auto writer = cluster.Data()->Upload(context.get(), &info);
  v1::UploadRequest header;
  header.mutable_header()->set_name(name);
  header.mutable_header()->set_size_bytes(static_cast<int64_t>(data.size()));
  header.mutable_header()->set_sha256_hex(Sha256::HexOf(data));
  writer->Write(header);
  for (size_t at = 0; at < data.size(); at += 1 << 20) {
    v1::UploadRequest chunk;
    chunk.set_chunk(data.substr(at, 1 << 20));
    writer->Write(chunk);
  }
  writer->WritesDone();
  EXPECT_TRUE(writer->Finish().ok());
  return info.id();
}

v1::Job Ingest(Cluster& cluster, const std::vector<std::string>& blob_ids) {
  v1::IngestParams params;
  for (const std::string& id : blob_ids) params.add_blob_ids(id);
  v1::SubmitJobRequest request;
  request.set_kind("ingest");
  request.mutable_params()->PackFrom(params);
  request.set_queue_unserved(true);  // the worker may not have announced itself yet
  v1::SubmitJobResponse response;
  EXPECT_TRUE(cluster.Jobs()->Submit(cluster.Context().get(), request, &response).ok());
  return cluster.WaitFor(response.job().id(), IsDone, absl::Seconds(60));
}

std::string Download(Cluster& cluster, const std::string& blob_id) {
  v1::DownloadRequest request;
  request.set_blob_id(blob_id);
  auto context = cluster.Context(Cluster::kViewer);
  auto reader = cluster.Data(Cluster::kViewer)->Download(context.get(), request);
  std::string json;
  v1::DownloadChunk chunk;
  while (reader->Read(&chunk)) json += chunk.data();
  EXPECT_TRUE(reader->Finish().ok());
  return json;
}

v1::IngestReport Report(Cluster& cluster, const v1::Job& job) {
  const std::string json = Download(cluster, job.results(0).blob_id());
  v1::IngestReport report;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(json, &report).ok()) << json;
  return report;
}

v1::Job IngestSimulatedHall(Cluster& cluster) {
  const std::string sim = cluster.dir() + "/sim";
  const std::string command =
      absl::StrCat(SCANFORGE_CLI_BIN, " simulate --out=", sim,
                   " --hall=16x12 --station_spacing=6 --step_mrad=6 --format=e57 2>/dev/null");
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  absl::StatusOr<std::string> e57 = ReadFileToString(sim + "/points.e57", "simulated survey");
  EXPECT_TRUE(e57.ok()) << e57.status();
  return Ingest(cluster, {Upload(cluster, "points.e57", e57.ok() ? *e57 : "")});
}

}  // namespace scanforge
