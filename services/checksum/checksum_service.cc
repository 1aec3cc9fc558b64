#include "services/checksum/checksum_service.h"

#include "absl/strings/str_cat.h"
#include "common/util/json.h"
#include "common/util/sha256.h"
#include "scanforge/v1/checksum.pb.h"

namespace scanforge {
namespace {

absl::Status RunChecksum(JobContext& context) {
  absl::StatusOr<v1::ChecksumParams> params = context.Params<v1::ChecksumParams>();
  if (!params.ok()) return params.status();
  if (params->blob_ids().empty()) return absl::InvalidArgumentError("blob_ids: at least one");

  // Total size first, so progress is by bytes, not by blob.
  int64_t total = 0;
  std::vector<absl::StatusOr<BlobInfo>> infos;
  for (const std::string& id : params->blob_ids()) {
    infos.push_back(context.store().GetBlobInfo(id));
    if (infos.back().ok()) total += infos.back()->size_bytes;
  }

  v1::ChecksumReport report;
  report.set_all_ok(true);
  int64_t done = 0;
  for (int i = 0; i < params->blob_ids_size(); ++i) {
    v1::BlobCheck* check = report.add_blobs();
    check->set_blob_id(params->blob_ids(i));
    if (!infos[i].ok()) {
      check->set_error(std::string(infos[i].status().message()));
      report.set_all_ok(false);
      continue;
    }
    check->set_name(infos[i]->name);
    check->set_recorded_sha256(infos[i]->sha256_hex);
    Sha256 hash;
    int64_t size = 0;
    absl::Status status =
        context.store().ReadBlob(params->blob_ids(i), [&](absl::string_view chunk) {
          hash.Update(chunk);
          size += static_cast<int64_t>(chunk.size());
          done += static_cast<int64_t>(chunk.size());
          context.SetProgress("read", total > 0 ? static_cast<double>(done) / total : 1.0,
                              absl::StrCat("blob ", i + 1, " of ", params->blob_ids_size()));
          return context.CheckStop();
        });
    if (context.stop_requested()) return context.CheckStop();
    check->set_size_bytes(size);
    if (!status.ok()) {
      check->set_error(std::string(status.message()));
      report.set_all_ok(false);
      continue;
    }
    check->set_read_sha256(hash.FinishHex());
    check->set_ok(check->read_sha256() == check->recorded_sha256());
    report.set_all_ok(report.all_ok() && check->ok());
  }
  report.set_bytes_read(done);

  return context.AddResult("checksum.json", "application/json", ToReportJson(report)).status();
}

}  // namespace

absl::Status RegisterChecksumService(ServiceRegistry& registry) {
  return registry.Register("checksum", "checksum", RunChecksum);
}

}  // namespace scanforge
