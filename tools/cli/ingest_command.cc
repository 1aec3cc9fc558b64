// `scanforge ingest FILE... --data_dir=DIR`: the ingest service run offline on local files.
#include <sys/stat.h>

#include <cstdio>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "common/util/file.h"
#include "common/util/json.h"
#include "services/ingest/ingest.h"
#include "tools/cli/command.h"
#include "tools/cli/commands.h"
#include "tools/cli/job_flags.h"
#include "tools/cli/local_store_session.h"
#include "tools/cli/terminal.h"

ABSL_FLAG(double, tile_size, 10.0, "Tile edge in metres.");
ABSL_FLAG(std::string, origins, "",
          "Scanner positions for files without poses: CSV 'name,x,y,z' or JSON {name: [x,y,z]}.");

ABSL_DECLARE_FLAG(std::string, data_dir);

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "ingest";

}  // namespace

int RunIngestCommand(int argc, char** argv) {
  const std::vector<std::string> files = ParseCommandLine(
      argc, argv,
      {.name = kCommand,
       .summary = "reads point-cloud files (e57 ptx las ply pcd xyz) into a tiled survey.",
       .usage = "FILE... [--data_dir=DIR] [--name=NAME] [--tile_size=M] [--origins=FILE]\n\n"
                "Runs offline on the data directory; prints the survey id.",
       .flag_files = {"tools/cli/ingest_command.cc", "tools/cli/job_flags.cc",
                      "gateway/gateway_flags.cc"}});
  if (files.empty()) return UsageError(kCommand, "give the files to ingest");
  IngestOptions options;
  options.name = absl::GetFlag(FLAGS_name);
  options.tiling.tile_size = absl::GetFlag(FLAGS_tile_size);
  if (options.tiling.tile_size < 0.5 || options.tiling.tile_size > 1000) {
    return UsageError(kCommand, "--tile_size: 0.5 to 1000 m");
  }
  if (const std::string path = absl::GetFlag(FLAGS_origins); !path.empty()) {
    absl::StatusOr<std::string> text = ReadFileToString(path, "origins");
    if (!text.ok()) return Fail(kCommand, text.status());
    absl::StatusOr<OriginTable> origins = ParseOrigins(*text, path);
    if (!origins.ok()) return Fail(kCommand, origins.status());
    options.origins = *std::move(origins);
  }
  std::vector<IngestInput> inputs;
  std::vector<std::string> content_ids;
  for (const std::string& file : files) {
    struct stat st;
    if (stat(file.c_str(), &st) != 0) return Fail(kCommand, absl::NotFoundError(file));
    inputs.push_back({file, file});
    content_ids.push_back(absl::StrCat(file, " ", st.st_size, " ", st.st_mtime));
  }
  absl::StatusOr<LocalStoreSession> session =
      LocalStoreSession::Open(absl::GetFlag(FLAGS_data_dir));
  if (!session.ok()) return Fail(kCommand, session.status());

  const std::string survey_id = SurveyIdFor(content_ids, options);
  const bool tty = IsTty(stderr);
  IngestMonitor monitor;
  monitor.progress = [tty](double fraction, const std::string& message) {
    if (tty)
      std::fprintf(stderr, "%s%s %s", kClearLine, ProgressBar(fraction, 30).c_str(),
                   message.c_str());
  };
  absl::StatusOr<IngestOutcome> outcome = IngestFiles(
      session->store.get(), Fence{}, survey_id,
      absl::StrCat("offline.", absl::ToUnixMillis(absl::Now())), inputs, options, monitor);
  if (tty) std::fprintf(stderr, "\n");
  if (!outcome.ok()) return Fail(kCommand, outcome.status());
  StoreWrite commit{Family::kSurveys, survey_id, outcome->survey.SerializeAsString(), false};
  if (absl::Status s = session->store->Write(Fence{}, {&commit, 1}); !s.ok()) {
    return Fail(kCommand, s);
  }
  std::fprintf(stderr, "%s", ToReportJson(outcome->report).c_str());
  std::printf("%s\n", survey_id.c_str());
  return 0;
}

}  // namespace scanforge::cli
