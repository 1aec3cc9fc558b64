// `scanforge export --survey=S --format=e57|las|ply|... --out=FILE`: a stored survey as a file.
#include <cstdio>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "common/formats/registry.h"
#include "services/ingest/export.h"
#include "tools/cli/command.h"
#include "tools/cli/commands.h"
#include "tools/cli/job_flags.h"
#include "tools/cli/local_store_session.h"
#include "tools/cli/terminal.h"

ABSL_FLAG(std::string, format, "", "e57, ptx, las, ply, pcd or xyz (default: from --out).");

ABSL_DECLARE_FLAG(std::string, data_dir);

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "export";

}  // namespace

int RunExportCommand(int argc, char** argv) {
  const std::vector<std::string> args = ParseCommandLine(
      argc, argv,
      {.name = kCommand,
       .summary = "writes a stored survey to a point-cloud file.",
       .usage = "--survey=ID --out=FILE [--format=e57|ptx|las|ply|pcd|xyz] [--data_dir=DIR]",
       .flag_files = {"tools/cli/export_command.cc", "tools/cli/job_flags.cc",
                      "gateway/gateway_flags.cc"}});
  if (!args.empty()) return UsageError(kCommand, "takes no arguments");
  const std::string out = absl::GetFlag(FLAGS_out);
  const std::string survey_id = absl::GetFlag(FLAGS_survey);
  if (out.empty() || survey_id.empty())
    return UsageError(kCommand, "--survey and --out are required");
  const std::string format_name = absl::GetFlag(FLAGS_format);
  absl::StatusOr<PointFormat> format =
      format_name.empty() ? FormatOfPath(out) : ParseFormat(format_name);
  if (!format.ok()) return UsageError(kCommand, format.status().message());

  absl::StatusOr<LocalStoreSession> session =
      LocalStoreSession::Open(absl::GetFlag(FLAGS_data_dir));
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
