#include "services/ground/adapter/ground_service.h"

#include "absl/strings/str_cat.h"
#include "common/util/scoped_directory.h"
#include "scanforge/v1/ground.pb.h"
#include "services/ground/adapter/ground_command.h"
#include "services/ground/adapter/ground_job.h"

namespace scanforge {
namespace {

absl::Status RunGround(JobContext& context) {
  absl::StatusOr<v1::GroundParams> params = context.Params<v1::GroundParams>();
  if (!params.ok()) return params.status();
  if (params->survey_id().empty()) return absl::InvalidArgumentError("survey_id: required");
  absl::StatusOr<GroundJobOptions> options = GroundJobOptionsFromParams(*params);
  if (!options.ok()) return options.status();
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(&context.store(), params->survey_id());
  if (!survey.ok()) return survey.status();

  absl::StatusOr<ScopedDirectory> spool = ScopedDirectory::CreateTemporary(
      absl::StrCat("scanforge-ground-", context.job().id(), "-", context.job().lease_epoch(), "-"));
  if (!spool.ok()) return spool.status();
  GroundMonitor monitor;
  monitor.progress = [&](absl::string_view phase, double fraction, const std::string& message) {
    context.SetProgress(phase, fraction, message);
  };
  monitor.check_stop = [&] { return context.CheckStop(); };
  absl::StatusOr<v1::GroundReport> report = RunGroundJob(*survey, *options, spool->path(), monitor);
  if (!report.ok()) return report.status();
  return context.AddResultFiles(report->files(), *spool);
}

}  // namespace

ServiceDefinition GroundService() {
  return {
      .name = "ground",
      .summary = "floor segmentation, height grid, deviation and ground-analysis maps",
      .kinds = {{.kind = "ground",
                 .params = v1::GroundParams::descriptor(),
                 .run = RunGround,
                 .check_params = CheckParamsWith<v1::GroundParams, GroundJobOptionsFromParams>}},
      .command = ServiceCommand{
          .name = "ground",
          .summary = "segment a survey's floor and write the ground analysis (offline)",
          .run = RunGroundCommand}};
}

}  // namespace scanforge
