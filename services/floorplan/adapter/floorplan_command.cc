#include "services/floorplan/adapter/floorplan_command.h"

#include <cstdio>
#include <filesystem>

#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/cli/local_store_session.h"
#include "common/cli/params_flags.h"
#include "common/cli/standard_flags.h"
#include "common/cli/terminal.h"
#include "common/survey/moving_voxels.h"
#include "services/floorplan/adapter/floorplan_job.h"
#include "services/ingest/adapter/local_ingest.h"

namespace scanforge {
namespace {

constexpr char kCommand[] = "floorplan";

void PrintReport(const std::string& out, const v1::FloorplanReport& report) {
  for (const std::string& warning : report.warnings()) {
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  for (const v1::FloorplanPhaseReport& phase : report.phases()) {
    std::fprintf(stderr, "%-20s %8.2f s  peak %8.1f MiB\n", phase.name().c_str(), phase.seconds(),
                 phase.peak_memory_mib());
  }
  for (const v1::FloorplanLayerReport& layer : report.layers()) {
    std::fprintf(stderr, "%-10s %5d polylines, %8lld vertices (%lld before simplification)\n",
                 layer.name().c_str(), layer.polylines(), static_cast<long long>(layer.vertices()),
                 static_cast<long long>(layer.vertices_refined()));
  }
  std::printf(
      "%s: %d x %d x %d voxels (F %llu, E %llu, U %llu), %llu moving points, %.1f s "
      "(%.2f M points/s)\n",
      out.c_str(), report.width(), report.length(), report.height(),
      static_cast<unsigned long long>(report.voxels_full()),
      static_cast<unsigned long long>(report.voxels_empty()),
      static_cast<unsigned long long>(report.voxels_unknown()),
      static_cast<unsigned long long>(report.moving_points()), report.seconds(),
      report.points_per_second() / 1e6);
}

}  // namespace

int RunFloorplanCommand(int argc, char** argv) {
  std::string out;
  std::string ground_dir;
  std::string data_dir = cli::kDefaultDataDir;
  std::vector<std::string> input;
  v1::FloorplanParams params;
  v1::IngestParams ingest;
  cli::FlagSet flags(
      {.name = "scanforge floorplan",
       .summary =
           "draws the floor plan of a survey (thesis ch. 4): one DXF layer per height limit.",
       .usage = "(FILE... | --survey=ID) --out=DIR [--height_limits=2.5,4.0] [--voxel=0.05] "
                "[--ground=DIR] [flags]",
       .details = "Input files are ingested into the data directory first. The floor f_g comes "
                  "from --ground (a\n`scanforge ground --out` directory) or is computed into "
                  "DIR/ground. Writes into DIR:\nfloorplan.dxf (layers H<mm> and STRUCTURAL), "
                  "floorplan.json, floorplan_H<mm>.png,\nstructural.png, moving_points.las, "
                  "floorplan_report.json.",
       .example = "scanforge floorplan scans/*.e57 --out=plan --height_limits=0.1,2.5"});
  flags.Add("out", &out, "Directory for the deliverables (created; all or none are written).");
  flags.Add("ground", &ground_dir,
            "A ground job's output directory to take f_g from (default: run the ground job).");
  cli::AddInputFlag(flags, &input);
  cli::AddDataDirFlag(flags, &data_dir);
  flags.Group("Floor plan (scanforge.v1.FloorplanParams)");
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
  absl::StatusOr<FloorplanJobOptions> options = FloorplanOptionsFromParams(params);
  if (!options.ok()) return cli::UsageError(kCommand, options.status().message());

  absl::StatusOr<cli::LocalStoreSession> session = cli::LocalStoreSession::Open(data_dir);
  if (!session.ok()) return cli::Fail(kCommand, session.status());
  absl::StatusOr<std::string> survey_id =
      CommandSurvey(*session, files, ingest, params.survey_id());
  if (!survey_id.ok()) return cli::Fail(kCommand, survey_id.status());
  absl::StatusOr<SurveyReader> survey =
      SurveyReader::Open(session->store.get(), *survey_id, {.keep_moving = true});
  if (!survey.ok()) return cli::Fail(kCommand, survey.status());

  cli::PhaseProgress progress;
  auto report_progress = [&](absl::string_view phase, double fraction, const std::string& message) {
    progress(phase, fraction, message);
  };
  absl::StatusOr<GroundDeliverables> ground =
      ground_dir.empty()
          ? ObtainGroundDeliverables(*session->store, *survey,
                                     (std::filesystem::path(out) / "ground").string(),
                                     GroundMonitor{.progress = report_progress, .check_stop = {}})
          : ReadGroundDeliverables(ground_dir);
  if (!ground.ok()) return cli::Fail(kCommand, ground.status());
  absl::StatusOr<FloorplanJobResult> result = RunFloorplanJob(
      *survey, *ground, *options, out,
      FloorplanMonitor{.progress = report_progress, .check_stop = {}, .moving_points = {}});
  progress.End();
  if (!result.ok()) return cli::Fail(kCommand, result.status());
  // Later offline jobs on this data directory leave the moving points out too.
  absl::StatusOr<StoreWrite> moving = MovingVoxelsWrite(*survey_id, result->moving);
  if (!moving.ok()) return cli::Fail(kCommand, moving.status());
  if (absl::Status s = session->store->Write(Fence{}, {&*moving, 1}); !s.ok()) {
    return cli::Fail(kCommand, s);
  }
  PrintReport(out, result->report);
  return 0;
}

}  // namespace scanforge
