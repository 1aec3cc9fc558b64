#include "services/collision/adapter/collision_command.h"

#include <cstdio>

#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/cli/local_store_session.h"
#include "common/cli/params_flags.h"
#include "common/cli/standard_flags.h"
#include "common/util/file.h"
#include "common/util/scoped_directory.h"
#include "services/collision/adapter/collision_job.h"
#include "services/collision/adapter/collision_service.h"
#include "services/ingest/adapter/local_ingest.h"

namespace scanforge {
namespace {

constexpr char kCommand[] = "collision";

void PrintReport(const std::string& out, const v1::CollisionReport& report) {
  for (const v1::CollisionVehicleReport& v : report.vehicles()) {
    std::fprintf(stderr, "vehicle %s: %d parts, OBB tree depth %d%s", v.name().c_str(), v.parts(),
                 v.tree_depth(), v.tree_rebuilt_balanced() ? " (rebuilt balanced)" : "");
    if (!v.mesh().empty()) {
      std::fprintf(stderr,
                   "; mesh %s: %lld vertices -> %lld hull vertices, volume overhead %.1f %%",
                   v.mesh().c_str(), static_cast<long long>(v.mesh_vertices()),
                   static_cast<long long>(v.hull_vertices()), 100 * v.volume_overhead());
    }
    std::fprintf(stderr, "\n");
  }
  for (const v1::CollisionRunReport& run : report.runs()) {
    std::printf("%s/%s: %s on %s: %lld poses, %lld in collision", out.c_str(), run.file().c_str(),
                run.vehicle().c_str(), run.path().c_str(), static_cast<long long>(run.poses()),
                static_cast<long long>(run.poses_in_collision()));
    if (run.has_first_collision_s()) std::printf(", first at s = %.3f m", run.first_collision_s());
    std::printf(" (%lld corridor points, %.3f s)\n", static_cast<long long>(run.corridor_points()),
                run.corridor_seconds() + run.check_seconds());
  }
}

}  // namespace

int RunCollisionCommand(int argc, char** argv) {
  std::string out;
  std::string ground_dir;
  std::string data_dir = cli::kDefaultDataDir;
  std::vector<std::string> input;
  v1::CollisionParams params;
  v1::IngestParams ingest;
  cli::FlagSet flags(
      {.name = "scanforge collision",
       .summary = "checks vehicles along paths against a survey (thesis ch. 5).",
       .usage = "(FILE... | --survey=ID) --vehicle=vehicle.json --path=path.json --out=DIR "
                "[--ground=DIR] [flags]",
       .details = "Input files are ingested into the data directory first. f_g comes from "
                  "--ground (a `scanforge ground\n--out` directory), else the survey's newest "
                  "ground job, else a ground run now. Writes into DIR:\ncollisions.json (one per "
                  "path of a --layout: <name>.collisions.json), layout.png, summary.csv,\n"
                  "collision.json. A vehicle.json \"mesh\" is read from --mesh, else from the "
                  "working directory.",
       .example = "scanforge collision --survey=s1 --vehicle=agv.json --path=aisle.json "
                  "--out=check"});
  flags.Add("out", &out, "Directory for the deliverables (created; all or none are written).");
  flags.Add("ground", &ground_dir, "A `scanforge ground --out` directory to take f_g from.");
  cli::AddInputFlag(flags, &input);
  cli::AddDataDirFlag(flags, &data_dir);
  flags.Group("Collision (scanforge.v1.CollisionParams)");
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
  absl::StatusOr<CollisionOptions> options = CollisionOptionsFromParams(params);
  if (!options.ok()) return cli::UsageError(kCommand, options.status().message());
  const MeshLoader meshes = [&](const std::string& mesh) -> absl::StatusOr<std::string> {
    if (!params.mesh().empty()) return params.mesh();
    return ReadFileToString(mesh, "mesh");
  };
  // The inputs are checked before anything is ingested or computed.
  absl::StatusOr<CollisionLayout> layout = CollisionLayoutFromParams(params, meshes, *options);
  if (!layout.ok()) return cli::Fail(kCommand, layout.status());

  absl::StatusOr<cli::LocalStoreSession> session = cli::LocalStoreSession::Open(data_dir);
  if (!session.ok()) return cli::Fail(kCommand, session.status());
  absl::StatusOr<std::string> survey_id =
      CommandSurvey(*session, files, ingest, params.survey_id());
  if (!survey_id.ok()) return cli::Fail(kCommand, survey_id.status());
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(session->store.get(), *survey_id);
  if (!survey.ok()) return cli::Fail(kCommand, survey.status());

  absl::StatusOr<ScopedDirectory> spool = ScopedDirectory::CreateTemporary("scanforge-collision-");
  if (!spool.ok()) return cli::Fail(kCommand, spool.status());
  GroundMonitor monitor;
  monitor.progress = [](absl::string_view phase, double, const std::string& message) {
    std::fprintf(stderr, "%s %s\n", std::string(phase).c_str(), message.c_str());
  };
  absl::StatusOr<GroundDeliverables> ground =
      ground_dir.empty()
          ? ObtainGroundDeliverables(*session->store, *survey, spool->Path("ground"), monitor)
          : ReadGroundDeliverables(ground_dir);
  if (!ground.ok()) return cli::Fail(kCommand, ground.status());
  absl::StatusOr<v1::CollisionReport> report =
      RunCollisionJob(*survey, *ground, *layout, *options, ProcessCorridorCache(), out, monitor);
  if (!report.ok()) return cli::Fail(kCommand, report.status());
  PrintReport(out, *report);
  return 0;
}

}  // namespace scanforge
