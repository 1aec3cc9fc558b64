#ifndef SCANFORGE_TOOLS_CLI_COMMAND_H_
#define SCANFORGE_TOOLS_CLI_COMMAND_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace scanforge::cli {

inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// How one command reads its command line.
struct CommandSpec {
  std::string name;     // as typed after `scanforge`
  std::string summary;  // first line of --help
  std::string usage;    // what follows "Usage: scanforge <name> "
  // Source files whose flags belong to the command (matched as path suffixes): --help lists
  // them, and setting any other scanforge flag is a usage error.
  std::vector<std::string> flag_files;
};

// Parses the flags of `argv` (argv[0] is "scanforge <name>") and returns the positional
// arguments after the command name. Every command links every flag of the binary, so a flag of
// another command would otherwise be accepted and silently ignored; that exits 2 instead.
std::vector<std::string> ParseCommandLine(int argc, char** argv, const CommandSpec& spec);

// Prints "scanforge <command>: <status>" to stderr and returns kExitFailure.
int Fail(absl::string_view command, const absl::Status& status);

// Prints "scanforge <command>: <message>" and where to find the usage; returns kExitUsage.
int UsageError(absl::string_view command, absl::string_view message);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_COMMAND_H_
