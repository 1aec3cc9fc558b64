// `scanforge export --survey=S --format=e57|las|ply|... --out=FILE`: a stored survey as a file.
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
  FlagSet flags(
      {.name = "scanforge export",
       .summary = "writes a stored survey to a point-cloud file (offline).",
       .usage = "--survey=ID --out=FILE [--format=e57|ptx|las|ply|pcd|xyz] [--data_dir=DIR]",
       .example = "scanforge export --survey=s0123 --out=survey.las"});
  flags.Add("survey", &survey_id, "Survey to export.");
  flags.Add("out", &out, "File to write.");
  flags.Add("format", &format_name, "e57, ptx, las, ply, pcd or xyz (default: from --out).");
  AddDataDirFlag(flags, &data_dir);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (!line.args().empty()) return UsageError(kCommand, "takes no arguments");
  if (out.empty() || survey_id.empty())
    return UsageError(kCommand, "--survey and --out are required");
  absl::StatusOr<PointFormat> format =
      format_name.empty() ? FormatOfPath(out) : ParseFormat(format_name);
  if (!format.ok()) return UsageError(kCommand, format.status().message());

  absl::StatusOr<LocalStoreSession> session = LocalStoreSession::Open(data_dir);
  if (!session.ok()) return Fail(kCommand, session.status());
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(session->store.get(), survey_id);
  if (!survey.ok()) return Fail(kCommand, survey.status());
  absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenPointWriter(out, *format);
  if (!writer.ok()) return Fail(kCommand, writer.status());
  const bool tty = IsTty(stderr);
  absl::StatusOr<uint64_t> points = ExportSurvey(*survey, **writer, [tty](double fraction) {
    if (tty) std::fprintf(stderr, "%s%s", kClearLine, ProgressBar(fraction, 30).c_str());
  });
  if (tty) std::fprintf(stderr, "\n");
  if (!points.ok()) return Fail(kCommand, points.status());
  std::printf("%s\t%llu points\n", out.c_str(), static_cast<unsigned long long>(*points));
  return 0;
}

}  // namespace scanforge::cli
