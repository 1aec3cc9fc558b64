#include "services/pipeline_plan.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/rpc/params_survey.h"
#include "scanforge/v1/floorplan.pb.h"
#include "scanforge/v1/ingest.pb.h"
#include "scanforge/v1/scanplan.pb.h"
#include "services/ingest/ingest.h"
#include "services/job_params.h"

namespace scanforge {
namespace {

// `params` (an Any of a message with a survey_id field) with survey_id set.
absl::Status SetSurveyId(google::protobuf::Any& params, const std::string& kind,
                         const std::string& survey_id) {
  google::protobuf::Any with_type = params;
  if (with_type.type_url().empty()) {
    // The kind's params at their defaults.
    absl::StatusOr<google::protobuf::Any> empty = ParamsFromJson(kind, "{}", "params");
    if (!empty.ok()) return empty.status();
    with_type = *std::move(empty);
  }
  if (absl::Status s = SetParamsSurveyId(with_type, survey_id); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(kind, ": ", s.message()));
  }
  params = std::move(with_type);
  return absl::OkStatus();
}

// The scan plan of the pipeline evaluates the stations the survey was scanned from on its floor
// plan, against the plan's tallest layer (what a scanner on its tripod sees past) unless the
// params name one.
absl::Status PrepareScanplan(const PlannedJob& floorplan, google::protobuf::Any& params) {
  v1::ScanplanParams scanplan;
  v1::FloorplanParams plan;
  if (!params.UnpackTo(&scanplan) || !floorplan.request.params().UnpackTo(&plan)) {
    return absl::InternalError("scanplan or floorplan params of another type");
  }
  scanplan.set_survey_stations(true);
  if (scanplan.layer().empty()) {
    double tallest = 2.5;  // FloorplanParams.height_limits' default
    if (plan.height_limits_size() > 0) {
      tallest = *std::max_element(plan.height_limits().begin(), plan.height_limits().end());
    }
    scanplan.set_layer(absl::StrCat("H", std::llround(tallest * 1000)));
  }
  params.PackFrom(scanplan);
  return absl::OkStatus();
}

}  // namespace

const std::vector<std::string>& PipelineDeliverables() {
  static const std::vector<std::string>* kinds =
      new std::vector<std::string>{"ground", "floorplan", "collision", "scanplan"};
  return *kinds;
}

absl::Status CheckDeliverables(const std::vector<std::string>& deliverables) {
  const std::vector<std::string>& known = PipelineDeliverables();
  for (const std::string& kind : deliverables) {
    if (std::find(known.begin(), known.end(), kind) == known.end()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "deliverables: unknown '", kind, "' (known: ", absl::StrJoin(known, ", "), ")"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<PipelinePlan> PlanPipeline(const PipelineInput& input) {
  if (input.blob_ids.empty()) return absl::InvalidArgumentError("blob_ids: at least one file");
  if (input.sha256_hex.size() != input.blob_ids.size()) {
    return absl::InvalidArgumentError("sha256_hex: one digest per blob");
  }
  if (absl::Status s = CheckDeliverables(input.deliverables); !s.ok()) return s;
  const std::vector<std::string>& known = PipelineDeliverables();
  v1::IngestParams ingest;
  for (const std::string& id : input.blob_ids) ingest.add_blob_ids(id);
  ingest.set_name(input.name);
  ingest.set_tile_size(input.tile_size);
  absl::StatusOr<IngestOptions> options = IngestOptionsFromParams(ingest, {});
  if (!options.ok()) return options.status();

  PipelinePlan plan;
  plan.survey_id = SurveyIdFor(input.sha256_hex, *options);
  PlannedJob& first = plan.jobs.emplace_back();
  first.request.set_kind("ingest");
  first.request.mutable_params()->PackFrom(ingest);
  // The pipeline's jobs follow the order of PipelineDeliverables, whatever order they came in.
  std::optional<size_t> ground, floorplan;
  for (const std::string& kind : known) {
    if (std::find(input.deliverables.begin(), input.deliverables.end(), kind) ==
        input.deliverables.end()) {
      continue;
    }
    if (kind == "collision" && !input.params_json.contains(kind)) {
      return absl::InvalidArgumentError(
          "params.collision: the vehicle and path (or a layout) to check are required");
    }
    if (kind == "scanplan" && !floorplan.has_value()) {
      return absl::InvalidArgumentError(
          "deliverables: scanplan evaluates the survey's stations on its floor plan; choose "
          "floorplan too");
    }
    PlannedJob job;
    job.request.set_kind(kind);
    job.request.set_survey_id(plan.survey_id);
    if (auto json = input.params_json.find(kind); json != input.params_json.end()) {
      absl::StatusOr<google::protobuf::Any> params =
          ParamsFromJson(kind, json->second, absl::StrCat("params.", kind));
      if (!params.ok()) return params.status();
      *job.request.mutable_params() = *std::move(params);
    }
    if (absl::Status s = SetSurveyId(*job.request.mutable_params(), kind, plan.survey_id);
        !s.ok()) {
      return s;
    }
    if (kind == "scanplan") {
      if (absl::Status s = PrepareScanplan(plan.jobs[*floorplan], *job.request.mutable_params());
          !s.ok()) {
        return s;
      }
    }
    if (absl::Status s = CheckJobParams(kind, job.request.params(), absl::StrCat("params.", kind));
        !s.ok()) {
      return s;
    }
    job.depends_on.push_back(0);
    // The floor plan and the collision check read the floor the ground job found; the scan
    // plan reads the floor plan.
    if (kind == "scanplan") {
      job.depends_on.push_back(*floorplan);
    } else if (kind != "ground" && ground.has_value()) {
      job.depends_on.push_back(*ground);
    }
    if (kind == "ground") ground = plan.jobs.size();
    if (kind == "floorplan") floorplan = plan.jobs.size();
    plan.jobs.push_back(std::move(job));
  }
  return plan;
}

absl::StatusOr<std::vector<v1::Job>> SubmitPlan(const PipelinePlan& plan, const SubmitFn& submit) {
  std::vector<v1::Job> jobs;
  for (const PlannedJob& planned : plan.jobs) {
    v1::SubmitJobRequest request = planned.request;
    for (size_t dependency : planned.depends_on) request.add_depends_on(jobs[dependency].id());
    absl::StatusOr<v1::Job> job = submit(request);
    if (!job.ok()) {
      return absl::Status(job.status().code(),
                          absl::StrCat(request.kind(), " job: ", job.status().message()));
    }
    jobs.push_back(*std::move(job));
  }
  return jobs;
}

}  // namespace scanforge
