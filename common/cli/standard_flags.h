#ifndef SCANFORGE_COMMON_CLI_STANDARD_FLAGS_H_
#define SCANFORGE_COMMON_CLI_STANDARD_FLAGS_H_

#include <string>
#include <vector>

#include "common/cli/flag_set.h"

namespace scanforge::cli {

// The data directory an offline command opens (the RocksDB store of `scanforge serve`).
inline constexpr char kDefaultDataDir[] = "scanforge-data";
void AddDataDirFlag(FlagSet& flags, std::string* data_dir);

// Input files: positional everywhere; `--input=a,b` (repeatable) is an alias for scripts that
// prefer a flag. InputFiles joins both, positional first.
void AddInputFlag(FlagSet& flags, std::vector<std::string>* inputs);
std::vector<std::string> InputFiles(const std::vector<std::string>& positional,
                                    const std::vector<std::string>& flagged);

}  // namespace scanforge::cli

#endif  // SCANFORGE_COMMON_CLI_STANDARD_FLAGS_H_
