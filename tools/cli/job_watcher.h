#ifndef SCANFORGE_TOOLS_CLI_JOB_WATCHER_H_
#define SCANFORGE_TOOLS_CLI_JOB_WATCHER_H_

#include <string>
#include <vector>

#include "absl/strings/string_view.h"
#include "tools/cli/connection.h"

namespace scanforge::cli {

// Follows each job until it is final, one line per job on stdout: redrawn in place on a
// terminal, printed anew on each change otherwise; the last line of a job is its outcome. Jobs
// that cannot be watched are reported on stderr as `scanforge <command>: ...`. Returns whether
// every job SUCCEEDED.
bool WatchUntilFinal(const Connection& connection, const std::vector<std::string>& job_ids,
                     absl::string_view command);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_JOB_WATCHER_H_
