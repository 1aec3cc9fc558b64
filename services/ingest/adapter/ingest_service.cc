#include "services/ingest/adapter/ingest_service.h"

#include <filesystem>
#include <fstream>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/survey/survey_writer.h"
#include "common/util/json.h"
#include "common/util/scoped_directory.h"
#include "scanforge/v1/ingest.pb.h"
#include "services/ingest/adapter/export_job.h"
#include "services/ingest/adapter/ingest_command.h"
#include "services/ingest/adapter/local_ingest.h"
#include "services/ingest/ingest.h"

namespace scanforge {
namespace {

// Copies an uploaded blob to a local file, since readers need random access and blobs may live
// on another host.
absl::Status Spool(JobContext& context, const BlobInfo& blob, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return absl::UnavailableError(absl::StrCat("cannot write spool file ", path));
  int64_t done = 0;
  absl::Status status = context.store().ReadBlob(blob.id, [&](absl::string_view chunk) {
    out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    done += static_cast<int64_t>(chunk.size());
    context.SetProgress(
        "spool", blob.size_bytes > 0 ? static_cast<double>(done) / blob.size_bytes : 1, blob.name);
    return out ? context.CheckStop() : absl::UnavailableError(absl::StrCat("writing ", path));
  });
  out.close();
  if (!status.ok()) return status;
  if (!out) return absl::UnavailableError(absl::StrCat("writing spool file ", path));
  return absl::OkStatus();
}

absl::Status RunIngest(JobContext& context) {
  absl::StatusOr<v1::IngestParams> params = context.Params<v1::IngestParams>();
  if (!params.ok()) return params.status();
  if (params->blob_ids().empty() && params->paths().empty()) {
    return absl::InvalidArgumentError("blob_ids or paths: at least one input file");
  }
  absl::StatusOr<OriginTable> origins = LoadOrigins(context.store(), *params);
  if (!origins.ok()) return origins.status();
  absl::StatusOr<IngestOptions> options = IngestOptionsFromParams(*params, *std::move(origins));
  if (!options.ok()) return options.status();

  absl::StatusOr<ScopedDirectory> spool = ScopedDirectory::CreateTemporary(
      absl::StrCat("scanforge-ingest-", context.job().id(), "-", context.job().lease_epoch(), "-"));
  if (!spool.ok()) return spool.status();
  std::vector<IngestInput> inputs;
  std::vector<std::string> content_ids;
  for (const std::string& id : params->blob_ids()) {
    absl::StatusOr<BlobInfo> blob = context.store().GetBlobInfo(id);
    if (!blob.ok()) return absl::NotFoundError(absl::StrCat("blob_ids: ", blob.status().message()));
    const std::string name = std::filesystem::path(blob->name).filename().string();
    const std::string path = spool->Path(absl::StrCat(inputs.size(), "-", name));
    if (absl::Status s = Spool(context, *blob, path); !s.ok()) return s;
    inputs.push_back({path, blob->name});
    content_ids.push_back(blob->sha256_hex);
  }
  for (const std::string& path : params->paths()) {
    absl::StatusOr<std::string> id = LocalFileContentId(path, "paths");
    if (!id.ok()) return id.status();
    inputs.push_back({path, path});
    content_ids.push_back(*std::move(id));
  }

  const std::string survey_id = SurveyIdFor(content_ids, *options);
  const std::string generation = absl::StrCat(context.job().id(), ".", context.job().lease_epoch());
  IngestMonitor monitor;
  monitor.progress = [&](double fraction, const std::string& message) {
    context.SetProgress("ingest", fraction, message);
  };
  monitor.check_stop = [&] { return context.CheckStop(); };
  absl::StatusOr<IngestOutcome> outcome = IngestFiles(&context.store(), context.fence(), survey_id,
                                                      generation, inputs, *options, monitor);
  if (!outcome.ok()) return outcome.status();
  context.AddCommitWrite(SurveyWriter::Commit(outcome->survey));
  return context.AddResult("ingest.json", "application/json", ToReportJson(outcome->report))
      .status();
}

// The origins file is read only when the job runs; its contents are checked then.
absl::Status CheckIngestParams(const google::protobuf::Message& params) {
  return IngestOptionsFromParams(static_cast<const v1::IngestParams&>(params), {}).status();
}

}  // namespace

ServiceDefinition IngestService() {
  return {
      .name = "ingest",
      .summary =
          "point-cloud files (E57, PTX, LAS, PLY, PCD, XYZ) into a tiled survey, and back "
          "out as the cleaned cloud",
      .kinds = {{.kind = "ingest",
                 .params = v1::IngestParams::descriptor(),
                 .run = RunIngest,
                 .check_params = CheckIngestParams},
                ExportJobKind()},
      .command = ServiceCommand{.name = "ingest",
                                .summary = "read point-cloud files into a tiled survey (offline)",
                                .run = RunIngestCommand}};
}

}  // namespace scanforge
