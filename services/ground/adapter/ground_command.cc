#include "services/ground/adapter/ground_command.h"

#include <cstdio>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/cli/local_store_session.h"
#include "common/cli/params_flags.h"
#include "common/cli/standard_flags.h"
#include "common/cli/terminal.h"
#include "services/ground/adapter/ground_job.h"
#include "services/ingest/adapter/local_ingest.h"

namespace scanforge {
namespace {

constexpr char kCommand[] = "ground";

void PrintReport(const std::string& out, const v1::GroundReport& report) {
  for (const std::string& warning : report.warnings()) {
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  const v1::GroundLengths& l = report.lengths();
  const std::string sparse =
      l.sparse_grow_radius() > l.grow_radius()
          ? absl::StrFormat(" (up to %.3g m far from the stations)", l.sparse_grow_radius())
          : "";
  std::fprintf(stderr,
               "lengths: voxel %.4g m, normal radius %.3g m, grow step %.3g m%s, grid %.3g m%s%s\n",
               l.voxel_size(), l.normal_radius(), l.grow_radius(), sparse.c_str(),
               l.grid_resolution(), l.derived().empty() ? "" : "; from the point spacing: ",
               absl::StrJoin(l.derived(), ", ").c_str());
  for (const v1::GroundPhaseReport& phase : report.phases()) {
    std::fprintf(stderr, "%-20s %12llu -> %12llu points %8.2f s\n", phase.name().c_str(),
                 static_cast<unsigned long long>(phase.points_in()),
                 static_cast<unsigned long long>(phase.points_out()), phase.seconds());
  }
  if (report.grid().floor_area_m2() > 0) {
    std::fprintf(stderr, "floor %.0f m² in the grid; gap filling and maps %.3f s per 1000 m²\n",
                 report.grid().floor_area_m2(), report.grid().area_seconds_per_1000_m2());
  }
  std::printf(
      "%s: %llu of %llu points ground, %d regions beyond %.1f mm, %.1f s (%.2f M points/s)\n",
      out.c_str(), static_cast<unsigned long long>(report.ground_points()),
      static_cast<unsigned long long>(report.survey_points()), report.regions_size(),
      report.tolerance_mm(), report.seconds(), report.points_per_second() / 1e6);
}

}  // namespace

int RunGroundCommand(int argc, char** argv) {
  std::string out;
  std::string data_dir = cli::kDefaultDataDir;
  std::vector<std::string> input;
  v1::GroundParams params;
  v1::IngestParams ingest;
  cli::FlagSet flags(
      {.name = "scanforge ground",
       .summary = "segments the floor of a survey (thesis ch. 3) and writes the ground analysis.",
       .usage = "(FILE... | --survey=ID) --out=DIR [--data_dir=DIR] [flags]",
       .details = "Input files are ingested into the data directory first. Writes into DIR: "
                  "classified.las (class 2\nground, 1 other), ground.e57 (coloured by height), "
                  "height_grid.f32 + height_grid.json,\nheight_map.png, deviation_map.png, "
                  "ground_analysis.png, ground.json (virtual points, phases,\nregions, "
                  "flatness). Runs offline on the data directory.",
       .example = "scanforge ground scans/*.e57 --out=ground --flatness=din18202-row3"});
  flags.Add("out", &out, "Directory for the deliverables (created; all or none are written).");
  cli::AddInputFlag(flags, &input);
  cli::AddDataDirFlag(flags, &data_dir);
  flags.Group("Ground (scanforge.v1.GroundParams)");
  if (absl::Status s = cli::BindParamsFlags(flags, params); !s.ok()) {
    return cli::Fail(kCommand, s);
  }
  if (absl::Status s = AddIngestFlags(flags, ingest); !s.ok()) return cli::Fail(kCommand, s);
  const cli::ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  const std::vector<std::string> files = cli::InputFiles(line.args(), input);
  if (out.empty()) return cli::UsageError(kCommand, "--out is required");
  if (params.survey_id().empty() == files.empty()) {
    return cli::UsageError(kCommand, "give input files or --survey, not both");
  }
  absl::StatusOr<GroundJobOptions> options = GroundJobOptionsFromParams(params);
  if (!options.ok()) return cli::UsageError(kCommand, options.status().message());

  absl::StatusOr<cli::LocalStoreSession> session = cli::LocalStoreSession::Open(data_dir);
  if (!session.ok()) return cli::Fail(kCommand, session.status());
  absl::StatusOr<std::string> survey_id =
      CommandSurvey(*session, files, ingest, params.survey_id());
  if (!survey_id.ok()) return cli::Fail(kCommand, survey_id.status());
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(session->store.get(), *survey_id);
  if (!survey.ok()) return cli::Fail(kCommand, survey.status());

  cli::PhaseProgress progress;
  GroundMonitor monitor;
  monitor.progress = [&](absl::string_view phase, double fraction, const std::string& message) {
    progress(phase, fraction, message);
  };
  absl::StatusOr<v1::GroundReport> report = RunGroundJob(*survey, *options, out, monitor);
  progress.End();
  if (!report.ok()) return cli::Fail(kCommand, report.status());
  PrintReport(out, *report);
  return 0;
}

}  // namespace scanforge
