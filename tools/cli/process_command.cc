// `scanforge process FILE... --out=DIR [--deliverables=ground,floorplan]`: the whole pipeline in
// one step. Uploads the files, submits ingest and the deliverables' jobs chained by depends_on
// (services/pipeline_plan.h, as the dashboard's upload form does), follows them and downloads
// every result into DIR/<kind>/. Through a gateway (the connection flags), or embedded with
// --data_dir: a gateway and workers in this process, on that store.
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/cli/standard_flags.h"
#include "common/util/file.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "services/pipeline_plan.h"
#include "spdlog/spdlog.h"
#include "tools/cli/commands.h"
#include "tools/cli/connection.h"
#include "tools/cli/embedded_server.h"
#include "tools/cli/job_results.h"
#include "tools/cli/job_watcher.h"
#include "tools/cli/upload_client.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "process";

absl::StatusOr<v1::Job> Submit(const Connection& connection, const v1::SubmitJobRequest& request) {
  std::unique_ptr<v1::JobService::Stub> stub = v1::JobService::NewStub(connection.channel());
  grpc::ClientContext context;
  connection.PrepareUnary(&context);
  v1::SubmitJobResponse response;
  if (absl::Status s = connection.Check(stub->Submit(&context, request, &response)); !s.ok()) {
    return s;
  }
  return response.job();
}

// Uploads, submits, follows and fetches; returns the exit code.
int Process(const Connection& connection, const std::vector<std::string>& files,
            PipelineInput input, const std::string& out) {
  for (const std::string& file : files) {
    absl::StatusOr<v1::BlobInfo> blob = UploadFile(
        connection, file, std::filesystem::path(file).filename().string(), /*media_type=*/"");
    if (!blob.ok()) return Fail(kCommand, blob.status());
    input.blob_ids.push_back(blob->id());
    input.sha256_hex.push_back(blob->sha256_hex());
  }
  absl::StatusOr<PipelinePlan> plan = PlanPipeline(input);
  if (!plan.ok()) return UsageError(kCommand, plan.status().message());
  absl::StatusOr<std::vector<v1::Job>> jobs = SubmitPlan(
      *plan, [&](const v1::SubmitJobRequest& request) { return Submit(connection, request); });
  if (!jobs.ok()) return Fail(kCommand, jobs.status());
  std::vector<std::string> ids;
  for (const v1::Job& job : *jobs) ids.push_back(job.id());
  std::fprintf(stderr, "survey %s: jobs %s\n", plan->survey_id.c_str(),
               absl::StrJoin(ids, " -> ").c_str());
  const bool succeeded = WatchUntilFinal(connection, ids, kCommand);
  // What succeeded is fetched even when a later job failed.
  int exit_code = succeeded ? 0 : kExitFailure;
  for (const v1::Job& job : *jobs) {
    const std::string dir = (std::filesystem::path(out) / job.kind()).string();
    absl::StatusOr<std::vector<std::string>> paths = FetchJobResults(connection, job.id(), dir);
    if (!paths.ok()) {
      if (succeeded) exit_code = Fail(kCommand, paths.status());
      continue;
    }
    for (const std::string& path : *paths) std::printf("%s\n", path.c_str());
  }
  std::fflush(stdout);
  return exit_code;
}

}  // namespace

int RunProcessCommand(int argc, char** argv) {
  ConnectionFlags connection_flags;
  std::vector<std::string> input_files;
  std::vector<std::string> deliverables = {"ground", "floorplan"};
  std::string out, data_dir, name, ground_params, floorplan_params, vehicle_file, path_file;
  double tile_size = 0;
  int32_t workers = 2;
  FlagSet flags(
      {.name = "scanforge process",
       .summary = "uploads survey files and runs the pipeline on them in one step.",
       .usage = "FILE... --out=DIR [--deliverables=ground,floorplan,collision,scanplan] "
                "[--vehicle=FILE --path=FILE] [--data_dir=DIR | --gateway=HOST:PORT]",
       .details = absl::StrCat(
           "Ingest, then each deliverable's job on the survey it makes, chained by depends_on; "
           "the results go\nto DIR/<kind>/. Deliverables: ",
           absl::StrJoin(PipelineDeliverables(), ", "),
           ".\nWith --data_dir, a gateway and workers run in this process on that store; "
           "without, the jobs go to the gateway of the connection flags."),
       .example = "scanforge process scans/*.e57 --out=deliverables --data_dir=scanforge-data"});
  AddInputFlag(flags, &input_files);
  flags.Add("out", &out, "Directory for the results (required), one folder per job kind.");
  flags.Add("deliverables", &deliverables, "Jobs to run after the ingest.");
  flags.Add("name", &name, "Survey name (default: the first file's stem).");
  flags.Add("tile_size", &tile_size, "Tile edge in metres (0: the ingest's default).");
  flags.Add("ground_params", &ground_params,
            "Params of the ground job as JSON (its `scanforge ground` flags' names).");
  flags.Add("floorplan_params", &floorplan_params,
            "Params of the floorplan job as JSON, e.g. '{\"height_limits\": [0.1, 2.5]}'.");
  flags.Add("vehicle", &vehicle_file, "collision: the vehicle.json to check along --path.");
  flags.Add("path", &path_file, "collision: the path.json the vehicle drives.");
  flags.Add("data_dir", &data_dir,
            "Run embedded: a gateway and workers in this process on the store in DIR.");
  flags.Add("workers", &workers, "Embedded: jobs run at once.");
  AddConnectionFlags(flags, &connection_flags);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  const std::vector<std::string> files = InputFiles(line.args(), input_files);
  if (files.empty()) return UsageError(kCommand, "no files given");
  if (out.empty()) return UsageError(kCommand, "--out is required");
  if (workers < 1) return UsageError(kCommand, "--workers: 1 or more");
  if (absl::Status s = CheckDeliverables(deliverables); !s.ok()) {
    return UsageError(kCommand, absl::StrCat("--", s.message()));
  }
  PipelineInput input;
  input.name = name;
  input.tile_size = tile_size;
  input.deliverables = deliverables;
  if (!ground_params.empty()) input.params_json["ground"] = ground_params;
  if (!floorplan_params.empty()) input.params_json["floorplan"] = floorplan_params;
  if (!vehicle_file.empty() || !path_file.empty()) {
    absl::StatusOr<std::string> vehicle = ReadFileToString(vehicle_file, "--vehicle");
    if (!vehicle.ok()) return UsageError(kCommand, vehicle.status().message());
    absl::StatusOr<std::string> path = ReadFileToString(path_file, "--path");
    if (!path.ok()) return UsageError(kCommand, path.status().message());
    google::protobuf::Struct collision;
    (*collision.mutable_fields())["vehicle"].set_string_value(*vehicle);
    (*collision.mutable_fields())["path"].set_string_value(*path);
    std::string json;
    if (!google::protobuf::util::MessageToJsonString(collision, &json).ok()) {
      return UsageError(kCommand, "--vehicle, --path: not UTF-8 text");
    }
    input.params_json["collision"] = json;
  }

  if (data_dir.empty()) {
    absl::StatusOr<Connection> connection = Connection::FromFlags(connection_flags);
    if (!connection.ok()) return Fail(kCommand, connection.status());
    return Process(*connection, files, std::move(input), out);
  }
  EmbeddedServerOptions options;
  options.gateway.listen = "127.0.0.1:0";
  options.gateway.data_dir = data_dir;
  options.workers = workers;
  absl::StatusOr<std::unique_ptr<EmbeddedServer>> server = EmbeddedServer::Start(options);
  if (!server.ok()) return Fail(kCommand, server.status());
  ChannelOptions channel;
  channel.target = absl::StrCat("127.0.0.1:", (*server)->gateway()->port());
  if (!(*server)->tokens().operator_token_file.empty()) {
    absl::StatusOr<std::string> token =
        ReadFileToString((*server)->tokens().operator_token_file, "operator token");
    if (!token.ok()) return Fail(kCommand, token.status());
    channel.token = std::string(absl::StripAsciiWhitespace(*token));
  }
  absl::StatusOr<Connection> connection = Connection::Open(channel);
  if (!connection.ok()) return Fail(kCommand, connection.status());
  const int exit_code = Process(*connection, files, std::move(input), out);
  (*server)->Stop(absl::ZeroDuration());
  return exit_code;
}

}  // namespace scanforge::cli
