#ifndef SCANFORGE_SERVICES_PIPELINE_PLAN_H_
#define SCANFORGE_SERVICES_PIPELINE_PLAN_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "scanforge/v1/jobs.pb.h"

namespace scanforge {

// "One step for the whole pipeline": uploaded survey files and the deliverables wanted, as the
// chain of jobs that makes them (ingest, then each deliverable's job on the survey it makes,
// joined by depends_on). The dashboard's pipeline form and `scanforge process` both plan with
// it.
struct PipelineInput {
  std::vector<std::string> blob_ids;
  // The blobs' SHA-256 digests, in the same order: an ingest's survey id is a function of its
  // inputs' contents and options (services/ingest SurveyIdFor), so the chained jobs can name
  // the survey before the ingest has run.
  std::vector<std::string> sha256_hex;
  std::string name;                       // the survey's; empty: the first file's stem
  double tile_size = 0;                   // 0: the ingest's default
  std::vector<std::string> deliverables;  // of PipelineDeliverables()
  // Params of a deliverable's job as its kind's JSON (e.g. floorplan's height_limits), by kind;
  // survey_id is set by the plan.
  std::map<std::string, std::string> params_json;
};

struct PlannedJob {
  v1::SubmitJobRequest request;
  std::vector<size_t> depends_on;  // indices of earlier jobs of the plan
};

struct PipelinePlan {
  std::string survey_id;
  std::vector<PlannedJob> jobs;  // the ingest first
};

// The deliverables a pipeline makes: "ground", then "floorplan" and "collision" (the latter
// needs params naming the vehicle and path, or a layout), each after the ground when it is
// chosen too, as the architecture orders them; "scanplan" after the floor plan: the evaluation
// of the stations the survey was scanned from on the plan's tallest layer.
const std::vector<std::string>& PipelineDeliverables();

// INVALID_ARGUMENT "deliverables: unknown 'x' (known: ...)" for one not in the list.
absl::Status CheckDeliverables(const std::vector<std::string>& deliverables);

// INVALID_ARGUMENT naming the field for an unknown deliverable or a bad param (checked as the
// kind's handler reads it).
absl::StatusOr<PipelinePlan> PlanPipeline(const PipelineInput& input);

// Submits the plan's jobs in order through `submit`, each naming the ids its dependencies got.
// Returns the jobs as submitted.
using SubmitFn = std::function<absl::StatusOr<v1::Job>(const v1::SubmitJobRequest& request)>;
absl::StatusOr<std::vector<v1::Job>> SubmitPlan(const PipelinePlan& plan, const SubmitFn& submit);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_PIPELINE_PLAN_H_
