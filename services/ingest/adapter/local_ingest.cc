#include "services/ingest/adapter/local_ingest.h"

#include <cstdio>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "common/cli/params_flags.h"
#include "common/cli/terminal.h"
#include "common/survey/survey_writer.h"
#include "common/util/file.h"

namespace scanforge {
namespace {

constexpr int64_t kMaxOriginsBytes = 16 << 20;

}  // namespace

absl::StatusOr<OriginTable> LoadOrigins(Store& store, const v1::IngestParams& params) {
  if (!params.origins_blob_id().empty()) {
    absl::StatusOr<BlobInfo> info = store.GetBlobInfo(params.origins_blob_id());
    if (!info.ok()) return info.status();
    if (info->size_bytes > kMaxOriginsBytes) {
      return absl::InvalidArgumentError("origins_blob_id: larger than 16 MiB");
    }
    absl::StatusOr<std::string> text = store.ReadBlobToString(info->id);
    if (!text.ok()) return text.status();
    return ParseOrigins(*text, info->name);
  }
  if (!params.origins_path().empty()) {
    absl::StatusOr<std::string> text = ReadFileToString(params.origins_path(), "origins");
    if (!text.ok()) return text.status();
    return ParseOrigins(*text, params.origins_path());
  }
  return OriginTable();
}

absl::Status AddIngestFlags(cli::FlagSet& flags, v1::IngestParams& params) {
  flags.Group("Ingest (scanforge.v1.IngestParams)");
  return cli::BindParamsFlags(flags, params);
}

absl::StatusOr<IngestOutcome> IngestLocalFiles(cli::LocalStoreSession& session,
                                               const v1::IngestParams& params) {
  absl::StatusOr<OriginTable> origins = LoadOrigins(*session.store, params);
  if (!origins.ok()) return origins.status();
  absl::StatusOr<IngestOptions> options = IngestOptionsFromParams(params, *std::move(origins));
  if (!options.ok()) return options.status();
  std::vector<IngestInput> inputs;
  std::vector<std::string> content_ids;
  for (const std::string& file : params.paths()) {
    absl::StatusOr<std::string> id = LocalFileContentId(file, "input");
    if (!id.ok()) return id.status();
    inputs.push_back({file, file});
    content_ids.push_back(*std::move(id));
  }
  const std::string survey_id = SurveyIdFor(content_ids, *options);
  const bool tty = cli::IsTty(stderr);
  IngestMonitor monitor;
  monitor.progress = [tty](double fraction, const std::string& message) {
    if (tty) {
      std::fprintf(stderr, "%s%s %s", cli::kClearLine, cli::ProgressBar(fraction, 30).c_str(),
                   message.c_str());
    }
  };
  absl::StatusOr<IngestOutcome> outcome = IngestFiles(
      session.store.get(), Fence{}, survey_id,
      absl::StrCat("offline.", absl::ToUnixMillis(absl::Now())), inputs, *options, monitor);
  if (tty) std::fprintf(stderr, "\n");
  if (!outcome.ok()) return outcome.status();
  const StoreWrite commit = SurveyWriter::Commit(outcome->survey);
  if (absl::Status s = session.store->Write(Fence{}, {&commit, 1}); !s.ok()) return s;
  return outcome;
}

absl::StatusOr<std::string> CommandSurvey(cli::LocalStoreSession& session,
                                          const std::vector<std::string>& files,
                                          v1::IngestParams params, const std::string& survey_id) {
  if (files.empty()) return survey_id;
  for (const std::string& file : files) params.add_paths(file);
  absl::StatusOr<IngestOutcome> outcome = IngestLocalFiles(session, params);
  if (!outcome.ok()) return outcome.status();
  std::fprintf(stderr, "survey %s: %llu points\n", outcome->survey.id().c_str(),
               static_cast<unsigned long long>(outcome->survey.point_count()));
  return outcome->survey.id();
}

}  // namespace scanforge
