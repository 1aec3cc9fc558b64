#ifndef SCANFORGE_COMMON_CLI_COMMAND_ERRORS_H_
#define SCANFORGE_COMMON_CLI_COMMAND_ERRORS_H_

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace scanforge::cli {

inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// Prints "scanforge <command>: <status>" to stderr and returns kExitFailure.
int Fail(absl::string_view command, const absl::Status& status);

// Prints "scanforge <command>: <message>" and where to find the usage; returns kExitUsage.
int UsageError(absl::string_view command, absl::string_view message);

}  // namespace scanforge::cli

#endif  // SCANFORGE_COMMON_CLI_COMMAND_ERRORS_H_
