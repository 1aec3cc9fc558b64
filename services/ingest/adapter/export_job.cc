#include "services/ingest/adapter/export_job.h"

#include <chrono>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/formats/registry.h"
#include "common/util/json.h"
#include "common/util/scoped_directory.h"
#include "scanforge/v1/export.pb.h"
#include "services/ingest/export.h"

namespace scanforge {
namespace {

struct ExportPlan {
  PointFormat format = PointFormat::kE57;
  bool classify = false;
  std::string file;  // the result's name
};

absl::StatusOr<ExportPlan> ExportPlanFromParams(const v1::ExportParams& params) {
  if (params.survey_id().empty()) return absl::InvalidArgumentError("survey_id: required");
  ExportPlan plan;
  plan.classify = params.classify();
  if (params.format().empty()) {
    plan.format = plan.classify ? PointFormat::kLas : PointFormat::kE57;
  } else {
    absl::StatusOr<PointFormat> format = ParseFormat(params.format());
    if (!format.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("format: ", format.status().message()));
    }
    plan.format = *format;
  }
  if (plan.classify && plan.format != PointFormat::kLas) {
    return absl::InvalidArgumentError(absl::StrCat(
        "classify: the classes are written in LAS (format las), not ", FormatName(plan.format)));
  }
  plan.file = plan.classify ? "classified.las" : absl::StrCat("cleaned.", FormatName(plan.format));
  return plan;
}

absl::Status RunExport(JobContext& context) {
  absl::StatusOr<v1::ExportParams> params = context.Params<v1::ExportParams>();
  if (!params.ok()) return params.status();
  absl::StatusOr<ExportPlan> plan = ExportPlanFromParams(*params);
  if (!plan.ok()) return plan.status();
  absl::StatusOr<SurveyReader> survey =
      SurveyReader::Open(&context.store(), params->survey_id(),
                         {.keep_cleaned = plan->classify, .keep_moving = plan->classify});
  if (!survey.ok()) return survey.status();
  // The file is written whole on local disk first: a result is published only complete.
  absl::StatusOr<ScopedDirectory> spool = ScopedDirectory::CreateTemporary(
      absl::StrCat("scanforge-export-", context.job().id(), "-", context.job().lease_epoch(), "-"));
  if (!spool.ok()) return spool.status();
  const std::string path = spool->Path(plan->file);
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPointWriter(path, plan->format);
  if (!writer.ok()) return writer.status();
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<uint64_t> written =
      ExportSurvey(*survey, **writer,
                   [&](double fraction) {
                     context.SetProgress("export", fraction, plan->file);
                     return context.CheckStop();
                   },
                   {.classify_exclusions = plan->classify});
  if (!written.ok()) return written.status();
  v1::ExportReport report;
  report.set_survey_id(params->survey_id());
  report.set_file(plan->file);
  report.set_format(FormatName(plan->format));
  report.set_points_written(*written);
  report.set_points_left_out(survey->record().point_count() - *written);
  report.set_seconds(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (absl::Status s = context.AddResultFile(plan->file, path); !s.ok()) return s;
  return context.AddResult("export.json", "application/json", ToReportJson(report)).status();
}

}  // namespace

JobKind ExportJobKind() {
  return {.kind = "export",
          .params = v1::ExportParams::descriptor(),
          .run = RunExport,
          .check_params = CheckParamsWith<v1::ExportParams, ExportPlanFromParams>};
}

}  // namespace scanforge
