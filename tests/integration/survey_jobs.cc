#include "tests/integration/survey_jobs.h"

#include <google/protobuf/util/json_util.h>

#include <cstdlib>

#include "absl/strings/str_cat.h"
#include "common/util/file.h"
#include "gtest/gtest.h"

namespace scanforge {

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

v1::IngestReport Report(Cluster& cluster, const v1::Job& job) {
  const std::string json = cluster.Download(job.results(0).blob_id(), Cluster::kViewer);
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
  return Ingest(cluster, {cluster.Upload("points.e57", e57.ok() ? *e57 : "")});
}

}  // namespace scanforge
