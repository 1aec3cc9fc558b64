#include "services/checksum/adapter/checksum_service.h"

#include <string>
#include <vector>

#include "common/util/json.h"
#include "scanforge/v1/checksum.pb.h"
#include "services/checksum/checksum.h"

namespace scanforge {
namespace {

absl::Status RunChecksum(JobContext& context) {
  absl::StatusOr<v1::ChecksumParams> params = context.Params<v1::ChecksumParams>();
  if (!params.ok()) return params.status();
  if (params->blob_ids().empty()) return absl::InvalidArgumentError("blob_ids: at least one");
  ChecksumMonitor monitor;
  monitor.progress = [&](double fraction, const std::string& message) {
    context.SetProgress("read", fraction, message);
  };
  monitor.check_stop = [&] { return context.CheckStop(); };
  const std::vector<std::string> ids(params->blob_ids().begin(), params->blob_ids().end());
  absl::StatusOr<v1::ChecksumReport> report = CheckBlobs(context.store(), ids, monitor);
  if (!report.ok()) return report.status();
  return context.AddResult("checksum.json", "application/json", ToReportJson(*report)).status();
}

}  // namespace

ServiceDefinition ChecksumService() {
  return {.name = "checksum",
          .summary = "re-reads stored blobs and verifies their sha256",
          .kinds = {{.kind = "checksum",
                     .params = v1::ChecksumParams::descriptor(),
                     .run = RunChecksum}},
          .command = std::nullopt};
}

}  // namespace scanforge
