// `scanforge export --survey=S --format=e57|las|ply|... --out=FILE [--classify]`: a stored survey
// as a file, without its cleaned and moving points or, with --classify, with them classified.
#include <cstdio>

#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/cli/local_store_session.h"
#include "common/cli/standard_flags.h"
#include "common/cli/terminal.h"
#include "common/formats/registry.h"
#include "services/ingest/export.h"
#include "tools/cli/commands.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "export";

}  // namespace

int RunExportCommand(int argc, char** argv) {
  std::string out, survey_id, format_name;
  std::string data_dir = kDefaultDataDir;
  bool classify = false;
  FlagSet flags(
      {.name = "scanforge export",
       .summary = "writes a stored survey to a point-cloud file (offline): the cleaned cloud.",
       .usage = "--survey=ID --out=FILE [--format=e57|ptx|las|ply|pcd|xyz] [--classify] "
                "[--data_dir=DIR]",
       .details = "Points removed by `scanforge clean` and the moving objects a floor plan job "
                  "found are left out; with --classify (LAS) every point is written, classified: "
                  "7 cleaned, 22 moving, the others their own class (1 when they have none).",
       .example = "scanforge export --survey=s0123 --out=cleaned.e57"});
  flags.Add("survey", &survey_id, "Survey to export.");
  flags.Add("out", &out, "File to write.");
  flags.Add("format", &format_name, "e57, ptx, las, ply, pcd or xyz (default: from --out).");
  flags.Add("classify", &classify,
            "Keep the cleaned and moving points, classified (LAS only: the format with classes).");
  AddDataDirFlag(flags, &data_dir);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (!line.args().empty()) return UsageError(kCommand, "takes no arguments");
  if (out.empty() || survey_id.empty())
    return UsageError(kCommand, "--survey and --out are required");
  absl::StatusOr<PointFormat> format =
      format_name.empty() ? FormatOfPath(out) : ParseFormat(format_name);
  if (!format.ok()) return UsageError(kCommand, format.status().message());
  if (classify && *format != PointFormat::kLas) {
    return UsageError(kCommand, "--classify writes LAS: name a .las --out or --format=las");
  }

  absl::StatusOr<LocalStoreSession> session = LocalStoreSession::Open(data_dir);
  if (!session.ok()) return Fail(kCommand, session.status());
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(
      session->store.get(), survey_id, {.keep_cleaned = classify, .keep_moving = classify});
  if (!survey.ok()) return Fail(kCommand, survey.status());
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPointWriter(out, *format);
  if (!writer.ok()) return Fail(kCommand, writer.status());
  const bool tty = IsTty(stderr);
  absl::StatusOr<uint64_t> points =
      ExportSurvey(*survey, **writer,
                   [tty](double fraction) {
                     if (tty)
                       std::fprintf(stderr, "%s%s", kClearLine, ProgressBar(fraction, 30).c_str());
                     return absl::OkStatus();
                   },
                   {.classify_exclusions = classify});
  if (tty) std::fprintf(stderr, "\n");
  if (!points.ok()) return Fail(kCommand, points.status());
  const uint64_t left_out = survey->record().point_count() - *points;
  std::printf("%s\t%llu points\t%llu left out\n", out.c_str(),
              static_cast<unsigned long long>(*points), static_cast<unsigned long long>(left_out));
  return 0;
}

}  // namespace scanforge::cli
