#include "common/cli/command_errors.h"

#include <cstdio>
#include <string>

namespace scanforge::cli {

int Fail(absl::string_view command, const absl::Status& status) {
  std::fprintf(stderr, "scanforge %s: %s\n", std::string(command).c_str(),
               status.ToString().c_str());
  return kExitFailure;
}

int UsageError(absl::string_view command, absl::string_view message) {
  const std::string name(command);
  std::fprintf(stderr, "scanforge %s: %s\nSee: scanforge %s --help\n", name.c_str(),
               std::string(message).c_str(), name.c_str());
  return kExitUsage;
}

}  // namespace scanforge::cli
