#include "services/scanplan/adapter/scanplan_service.h"

#include <filesystem>
#include <map>

#include "absl/strings/str_cat.h"
#include "common/survey/survey_reader.h"
#include "common/survey/survey_results.h"
#include "common/util/file.h"
#include "common/util/scoped_directory.h"
#include "scanforge/v1/scanplan.pb.h"
#include "services/scanplan/adapter/scanplan_command.h"
#include "services/scanplan/adapter/scanplan_job.h"

namespace scanforge {
namespace {

// The floor plan job's deliverable a survey's scan plan reads.
constexpr char kSurveyPlanFile[] = "floorplan.dxf";

// An input file of the job: an uploaded blob (its name gives the format) or a path on the
// worker's host. Both empty: none.
absl::Status ReadInput(JobContext& context, const std::string& blob_id, const std::string& path,
                       absl::string_view field, std::string* name, std::string* bytes) {
  if (!blob_id.empty() && !path.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": give the blob or the path, not both"));
  }
  if (!blob_id.empty()) {
    absl::StatusOr<BlobInfo> blob = context.store().GetBlobInfo(blob_id);
    if (!blob.ok()) return absl::NotFoundError(absl::StrCat(field, ": ", blob.status().message()));
    absl::StatusOr<std::string> data = context.store().ReadBlobToString(blob_id);
    if (!data.ok()) return data.status();
    *name = std::filesystem::path(blob->name).filename().string();
    *bytes = *std::move(data);
  } else if (!path.empty()) {
    absl::StatusOr<std::string> data = ReadFileToString(path, field);
    if (!data.ok()) return data.status();
    *name = path;
    *bytes = *std::move(data);
  }
  return absl::OkStatus();
}

// The plan of a job that names none: the newest floor plan job's DXF of the survey.
absl::Status ReadSurveyPlan(JobContext& context, const std::string& survey_id,
                            ScanplanInput& input) {
  absl::StatusOr<std::optional<JobResults>> floorplan =
      NewestJobResults(context.store(), survey_id, "floorplan");
  if (!floorplan.ok()) return floorplan.status();
  auto dxf = floorplan->has_value() ? (*floorplan)->blob_ids.find(kSurveyPlanFile)
                                    : std::map<std::string, std::string>::const_iterator();
  if (!floorplan->has_value() || dxf == (*floorplan)->blob_ids.end()) {
    return absl::FailedPreconditionError(absl::StrCat("survey_id: survey ", survey_id, " has no ",
                                                      kSurveyPlanFile, " (run a floorplan job)"));
  }
  return ReadInput(context, dxf->second, "", "survey_id", &input.plan_name, &input.plan);
}

// The stations the survey was scanned from, as a placement to evaluate: its scans' origins in
// scan order, as CSV `order,x,y`.
absl::Status ReadSurveyStations(JobContext& context, const std::string& survey_id,
                                ScanplanInput& input) {
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(&context.store(), survey_id);
  if (!survey.ok()) return survey.status();
  std::string csv;
  for (uint32_t i = 0; i < survey->record().scan_count(); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = survey->Scan(i);
    if (!scan.ok()) return scan.status();
    if (!scan->has_origin()) {
      return absl::FailedPreconditionError(absl::StrCat(
          "survey_stations: scan ", scan->name(), " of survey ", survey_id, " has no origin"));
    }
    absl::StrAppend(&csv, i + 1, ",", scan->origin().x(), ",", scan->origin().y(), "\n");
  }
  input.stations_name = "survey_stations.csv";
  input.stations = std::move(csv);
  return absl::OkStatus();
}

absl::Status RunScanplan(JobContext& context) {
  absl::StatusOr<v1::ScanplanParams> params = context.Params<v1::ScanplanParams>();
  if (!params.ok()) return params.status();
  absl::StatusOr<ScanplanOptions> options = ScanplanOptionsFromParams(*params);
  if (!options.ok()) return options.status();
  ScanplanInput input;
  if (absl::Status s = ReadInput(context, params->plan_blob_id(), params->plan_path(), "plan",
                                 &input.plan_name, &input.plan);
      !s.ok()) {
    return s;
  }
  if (input.plan_name.empty() && !params->survey_id().empty()) {
    if (absl::Status s = ReadSurveyPlan(context, params->survey_id(), input); !s.ok()) return s;
  }
  if (input.plan_name.empty()) {
    return absl::InvalidArgumentError(
        "plan_blob_id, plan_path or survey_id: a floor plan is required");
  }
  if (absl::Status s = ReadInput(context, params->stations_blob_id(), params->stations_path(),
                                 "stations", &input.stations_name, &input.stations);
      !s.ok()) {
    return s;
  }
  if (params->survey_stations()) {
    if (params->survey_id().empty() || !input.stations_name.empty()) {
      return absl::InvalidArgumentError(
          "survey_stations: needs survey_id, and no stations file beside it");
    }
    if (absl::Status s = ReadSurveyStations(context, params->survey_id(), input); !s.ok()) {
      return s;
    }
  }

  absl::StatusOr<ScopedDirectory> spool = ScopedDirectory::CreateTemporary(absl::StrCat(
      "scanforge-scanplan-", context.job().id(), "-", context.job().lease_epoch(), "-"));
  if (!spool.ok()) return spool.status();
  PlanMonitor monitor;
  monitor.progress = [&](absl::string_view phase, double fraction, const std::string& message) {
    context.SetProgress(phase, fraction, message);
  };
  monitor.check_stop = [&] { return context.CheckStop(); };
  absl::StatusOr<v1::ScanplanReport> report =
      RunScanplanJob(input, *options, spool->path(), monitor);
  if (!report.ok()) return report.status();
  return context.AddResultFiles(report->files(), *spool);
}

}  // namespace

ServiceDefinition ScanplanService() {
  return {
      .name = "scanplan",
      .summary = "scan station planning from a floor plan (coverage, overlap, walking order)",
      .kinds = {{.kind = "scanplan",
                 .params = v1::ScanplanParams::descriptor(),
                 .run = RunScanplan,
                 .check_params = CheckParamsWith<v1::ScanplanParams, ScanplanOptionsFromParams>}},
      .command =
          ServiceCommand{.name = "scanplan",
                         .summary = "plan or evaluate scanner stations on a floor plan (offline)",
                         .run = RunScanplanCommand}};
}

}  // namespace scanforge
