#include "services/floorplan/adapter/floorplan_service.h"

#include "absl/strings/str_cat.h"
#include "common/survey/moving_voxels.h"
#include "common/util/scoped_directory.h"
#include "scanforge/v1/floorplan.pb.h"
#include "services/floorplan/adapter/floorplan_command.h"
#include "services/floorplan/adapter/floorplan_job.h"

namespace scanforge {
namespace {

absl::Status RunFloorplan(JobContext& context) {
  absl::StatusOr<v1::FloorplanParams> params = context.Params<v1::FloorplanParams>();
  if (!params.ok()) return params.status();
  if (params->survey_id().empty()) return absl::InvalidArgumentError("survey_id: required");
  absl::StatusOr<FloorplanJobOptions> options = FloorplanOptionsFromParams(*params);
  if (!options.ok()) return options.status();
  // With the moving points of the last plan: this job finds them again and replaces the record.
  absl::StatusOr<SurveyReader> survey =
      SurveyReader::Open(&context.store(), params->survey_id(), {.keep_moving = true});
  if (!survey.ok()) return survey.status();

  absl::StatusOr<ScopedDirectory> spool = ScopedDirectory::CreateTemporary(absl::StrCat(
      "scanforge-floorplan-", context.job().id(), "-", context.job().lease_epoch(), "-"));
  if (!spool.ok()) return spool.status();
  auto progress = [&](absl::string_view phase, double fraction, const std::string& message) {
    context.SetProgress(phase, fraction, message);
  };
  auto check_stop = [&] { return context.CheckStop(); };
  // The survey's newest ground result or, when it has none, one computed here first.
  absl::StatusOr<GroundDeliverables> ground = ObtainGroundDeliverables(
      context.store(), *survey, spool->Path("ground"),
      GroundMonitor{.progress =
                        [&](absl::string_view phase, double fraction, const std::string& message) {
                          context.SetProgress(absl::StrCat("ground/", phase), fraction, message);
                        },
                    .check_stop = check_stop});
  if (!ground.ok()) return ground.status();
  FloorplanMonitor monitor{.progress = progress, .check_stop = check_stop, .moving_points = {}};
  absl::StatusOr<FloorplanJobResult> result =
      RunFloorplanJob(*survey, *ground, *options, spool->Path("plan"), monitor);
  if (!result.ok()) return result.status();
  result->moving.set_job_id(context.job().id());
  absl::StatusOr<StoreWrite> moving = MovingVoxelsWrite(params->survey_id(), result->moving);
  if (!moving.ok()) return moving.status();
  context.AddCommitWrite(*moving);
  for (const std::string& name : result->report.files()) {
    context.SetProgress("publish", 0, name);
    if (absl::Status s = context.AddResultFile(name, spool->Path("plan/" + name)); !s.ok()) {
      return s;
    }
  }
  return absl::OkStatus();
}

}  // namespace

ServiceDefinition FloorplanService() {
  return {
      .name = "floorplan",
      .summary =
          "2D floor plans (DXF layer per height limit), structural elements, moving "
          "objects",
      .kinds = {{.kind = "floorplan",
                 .params = v1::FloorplanParams::descriptor(),
                 .run = RunFloorplan,
                 .check_params = CheckParamsWith<v1::FloorplanParams, FloorplanOptionsFromParams>}},
      .command =
          ServiceCommand{.name = "floorplan",
                         .summary = "draw a survey's floor plan as DXF, JSON and PNG (offline)",
                         .run = RunFloorplanCommand}};
}

}  // namespace scanforge
