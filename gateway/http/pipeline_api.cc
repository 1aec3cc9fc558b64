// POST /api/pipeline: uploaded files and the deliverables wanted, submitted as the chain of jobs
// that makes them (services/pipeline_plan.h), each through JobService.Submit. Body:
// {"blob_ids": [...], "name", "tile_size", "deliverables": ["ground", "floorplan"],
//  "params": {"floorplan": {"height_limits": [0.1, 2.5]}}, "queue_unserved": false}.
// Reply: {"survey_id", "jobs": [...]}.
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/rpc/status.h"
#include "gateway/http/api_context.h"
#include "gateway/http/http_reply.h"
#include "services/pipeline_plan.h"

namespace scanforge::http {
namespace {

absl::StatusOr<std::vector<std::string>> Strings(const google::protobuf::Struct& body,
                                                 const std::string& field) {
  std::vector<std::string> out;
  auto it = body.fields().find(field);
  if (it == body.fields().end()) return out;
  if (!it->second.has_list_value()) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": a list of strings"));
  }
  for (const google::protobuf::Value& value : it->second.list_value().values()) {
    if (!value.has_string_value()) {
      return absl::InvalidArgumentError(absl::StrCat(field, ": a list of strings"));
    }
    out.push_back(value.string_value());
  }
  return out;
}

absl::StatusOr<PipelineInput> InputOf(const google::protobuf::Struct& body, BlobStore* blobs) {
  PipelineInput input;
  absl::StatusOr<std::vector<std::string>> blob_ids = Strings(body, "blob_ids");
  if (!blob_ids.ok()) return blob_ids.status();
  input.blob_ids = *std::move(blob_ids);
  // The digests the store recorded, not ones a client claims.
  for (const std::string& id : input.blob_ids) {
    absl::StatusOr<BlobInfo> info = blobs->Info(id);
    if (!info.ok()) return absl::NotFoundError(absl::StrCat("blob_ids: ", info.status().message()));
    input.sha256_hex.push_back(info->sha256_hex);
  }
  absl::StatusOr<std::vector<std::string>> deliverables = Strings(body, "deliverables");
  if (!deliverables.ok()) return deliverables.status();
  input.deliverables = *std::move(deliverables);
  if (auto name = body.fields().find("name"); name != body.fields().end()) {
    input.name = name->second.string_value();
  }
  if (auto tile = body.fields().find("tile_size"); tile != body.fields().end()) {
    input.tile_size = tile->second.number_value();
  }
  if (auto params = body.fields().find("params"); params != body.fields().end()) {
    for (const auto& [kind, value] : params->second.struct_value().fields()) {
      std::string json;
      if (!google::protobuf::util::MessageToJsonString(value, &json).ok()) {
        return absl::InvalidArgumentError(absl::StrCat("params.", kind, ": not JSON"));
      }
      input.params_json[kind] = json;
    }
  }
  return input;
}

}  // namespace

void RegisterPipelineApi(httplib::Server& server, ApiContext& api) {
  server.Post(
      "/api/pipeline",
      Authorized(api, Role::kOperator, [&api](const auto& request, auto& response) {
        google::protobuf::Struct body;
        if (absl::Status s = ParseBody(request, &body); !s.ok()) return ReplyError(response, s);
        absl::StatusOr<PipelineInput> input = InputOf(body, api.blobs);
        if (!input.ok()) return ReplyError(response, input.status());
        absl::StatusOr<PipelinePlan> plan = PlanPipeline(*input);
        if (!plan.ok()) return ReplyError(response, plan.status());
        // As on Submit: queue the jobs even if no worker serves their kinds now.
        const bool queue_unserved = body.fields().contains("queue_unserved") &&
                                    body.fields().at("queue_unserved").bool_value();
        absl::StatusOr<std::vector<v1::Job>> jobs = SubmitPlan(
            *plan, [&api, queue_unserved](v1::SubmitJobRequest submit) -> absl::StatusOr<v1::Job> {
              submit.set_queue_unserved(queue_unserved);
              grpc::ServerContext context;
              v1::SubmitJobResponse reply;
              const grpc::Status status = api.jobs->Submit(&context, &submit, &reply);
              if (!status.ok()) return FromGrpcStatus(status);
              return reply.job();
            });
        if (!jobs.ok()) return ReplyError(response, jobs.status());
        std::vector<std::string> json;
        for (const v1::Job& job : *jobs) json.push_back(MessageJson(job));
        ReplyJson(response, absl::StrCat("{\"survey_id\": ", JsonQuote(plan->survey_id),
                                         ", \"jobs\": [", absl::StrJoin(json, ",\n"), "]}"));
      }));
}

}  // namespace scanforge::http
