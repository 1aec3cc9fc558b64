// `scanforge upload FILE...`: stores files as blobs, declaring each one's size and SHA-256 so
// that the gateway refuses a transfer that does not match the file.
#include <cstdio>
#include <filesystem>

#include "absl/strings/str_cat.h"
#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/cli/standard_flags.h"
#include "tools/cli/commands.h"
#include "tools/cli/connection.h"
#include "tools/cli/upload_client.h"

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "upload";

}  // namespace

int RunUploadCommand(int argc, char** argv) {
  ConnectionFlags connection_flags;
  std::string blob_name, media_type;
  std::vector<std::string> input;
  FlagSet flags({.name = "scanforge upload",
                 .summary = "uploads files as blobs and prints `<blob_id>\\t<file>` for each.",
                 .usage = "FILE... [--name=NAME] [--media_type=TYPE]",
                 .example = "scanforge upload scans/*.e57"});
  AddInputFlag(flags, &input);
  flags.Add("name", &blob_name,
            "Name of the stored blob (default: the file's base name), only with one file.");
  flags.Add("media_type", &media_type,
            "Media type of the blobs (default: from the extension, application/octet-stream when "
            "unknown).");
  AddConnectionFlags(flags, &connection_flags);
  const ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  const std::vector<std::string> files = InputFiles(line.args(), input);
  if (files.empty()) return UsageError(kCommand, "no files given");
  if (!blob_name.empty() && files.size() > 1) {
    return UsageError(kCommand, "--name names one file, not several");
  }
  absl::StatusOr<Connection> connection = Connection::FromFlags(connection_flags);
  if (!connection.ok()) return Fail(kCommand, connection.status());
  for (const std::string& file : files) {
    const std::string name =
        blob_name.empty() ? std::filesystem::path(file).filename().string() : blob_name;
    absl::StatusOr<v1::BlobInfo> info = UploadFile(*connection, file, name, media_type);
    if (!info.ok()) return Fail(kCommand, info.status());
    std::printf("%s\t%s\n", info->id().c_str(), file.c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace scanforge::cli
