#include "services/checksum/checksum.h"

#include <vector>

#include "absl/strings/str_cat.h"
#include "common/util/sha256.h"

namespace scanforge {

absl::StatusOr<v1::ChecksumReport> CheckBlobs(Store& store, absl::Span<const std::string> blob_ids,
                                              const ChecksumMonitor& monitor) {
  // Total size first, so progress is by bytes, not by blob.
  int64_t total = 0;
  std::vector<absl::StatusOr<BlobInfo>> infos;
  for (const std::string& id : blob_ids) {
    infos.push_back(store.GetBlobInfo(id));
    if (infos.back().ok()) total += infos.back()->size_bytes;
  }

  v1::ChecksumReport report;
  report.set_all_ok(true);
  int64_t done = 0;
  for (size_t i = 0; i < blob_ids.size(); ++i) {
    v1::BlobCheck* check = report.add_blobs();
    check->set_blob_id(blob_ids[i]);
    if (!infos[i].ok()) {
      check->set_error(std::string(infos[i].status().message()));
      report.set_all_ok(false);
      continue;
    }
    check->set_name(infos[i]->name);
    check->set_recorded_sha256(infos[i]->sha256_hex);
    Sha256 hash;
    int64_t size = 0;
    bool stopped = false;
    absl::Status status = store.ReadBlob(blob_ids[i], [&](absl::string_view chunk) {
      hash.Update(chunk);
      size += static_cast<int64_t>(chunk.size());
      done += static_cast<int64_t>(chunk.size());
      monitor.progress(total > 0 ? static_cast<double>(done) / total : 1.0,
                       absl::StrCat("blob ", i + 1, " of ", blob_ids.size()));
      absl::Status stop = monitor.check_stop();
      stopped = !stop.ok();
      return stop;
    });
    if (stopped) return status;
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
  return report;
}

}  // namespace scanforge
