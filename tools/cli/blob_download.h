#ifndef SCANFORGE_TOOLS_CLI_BLOB_DOWNLOAD_H_
#define SCANFORGE_TOOLS_CLI_BLOB_DOWNLOAD_H_

#include <string>

#include "absl/status/statusor.h"
#include "scanforge/v1/data.pb.h"
#include "tools/cli/connection.h"

namespace scanforge::cli {

// Downloads a blob to `path`. The bytes go to `.<name>.partial` beside it and are renamed into
// place only once their size and SHA-256 match the blob's record, so `path` never holds a
// truncated or corrupt file. Returns the blob's record.
absl::StatusOr<v1::BlobInfo> DownloadBlob(const Connection& connection, const std::string& blob_id,
                                          const std::string& path);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_BLOB_DOWNLOAD_H_
