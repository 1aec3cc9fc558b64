#ifndef SCANFORGE_TOOLS_CLI_JOB_FLAGS_H_
#define SCANFORGE_TOOLS_CLI_JOB_FLAGS_H_

#include <string>

#include "absl/flags/declare.h"

// Flags that several commands share: one binary can define a flag name only once.
ABSL_DECLARE_FLAG(std::string, kind);
ABSL_DECLARE_FLAG(std::string, survey);
ABSL_DECLARE_FLAG(std::string, out);
ABSL_DECLARE_FLAG(std::string, name);

#endif  // SCANFORGE_TOOLS_CLI_JOB_FLAGS_H_
