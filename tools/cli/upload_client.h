#ifndef SCANFORGE_TOOLS_CLI_UPLOAD_CLIENT_H_
#define SCANFORGE_TOOLS_CLI_UPLOAD_CLIENT_H_

#include <string>

#include "absl/status/statusor.h"
#include "scanforge/v1/data.pb.h"
#include "tools/cli/connection.h"

namespace scanforge::cli {

// Uploads the file at `path` as blob `name` (media type from the extension when empty),
// declaring its size and SHA-256 so that the gateway refuses a transfer that does not match;
// a progress bar on a terminal's stderr.
absl::StatusOr<v1::BlobInfo> UploadFile(const Connection& connection, const std::string& path,
                                        const std::string& name, const std::string& media_type);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_UPLOAD_CLIENT_H_
