#include "services/ingest/adapter/ingest_command.h"

#include <cstdio>

#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/cli/local_store_session.h"
#include "common/cli/standard_flags.h"
#include "common/util/json.h"
#include "services/ingest/adapter/local_ingest.h"

namespace scanforge {

int RunIngestCommand(int argc, char** argv) {
  constexpr char kCommand[] = "ingest";
  std::string data_dir = cli::kDefaultDataDir;
  std::vector<std::string> input;
  v1::IngestParams params;
  cli::FlagSet flags({.name = "scanforge ingest",
                      .summary = "reads point-cloud files (e57 ptx las ply pcd xyz) into a tiled "
                                 "survey, offline on a data directory; prints the survey id.",
                      .usage = "FILE... [--data_dir=DIR] [--name=NAME] [--tile_size=M] "
                               "[--origins=FILE]",
                      .details = "Formats without scanner poses (LAS, PLY, PCD, XYZ) take them "
                                 "from --origins. The same files ingested\nagain give the same "
                                 "survey id.",
                      .example = "scanforge ingest scans/*.e57 --data_dir=scanforge-data"});
  cli::AddInputFlag(flags, &input);
  cli::AddDataDirFlag(flags, &data_dir);
  if (absl::Status s = AddIngestFlags(flags, params); !s.ok()) return cli::Fail(kCommand, s);
  const cli::ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  for (const std::string& file : cli::InputFiles(line.args(), input)) params.add_paths(file);
  if (params.paths().empty()) return cli::UsageError(kCommand, "give the files to ingest");

  absl::StatusOr<cli::LocalStoreSession> session = cli::LocalStoreSession::Open(data_dir);
  if (!session.ok()) return cli::Fail(kCommand, session.status());
  absl::StatusOr<IngestOutcome> outcome = IngestLocalFiles(*session, params);
  if (!outcome.ok()) return cli::Fail(kCommand, outcome.status());
  std::fprintf(stderr, "%s", ToReportJson(outcome->report).c_str());
  std::printf("%s\n", outcome->survey.id().c_str());
  return 0;
}

}  // namespace scanforge
