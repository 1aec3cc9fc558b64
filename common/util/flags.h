#ifndef SCANFORGE_COMMON_UTIL_FLAGS_H_
#define SCANFORGE_COMMON_UTIL_FLAGS_H_

#include <string>
#include <vector>

#include "absl/strings/string_view.h"

namespace scanforge {

// absl::ParseCommandLine with two conveniences every scanforge binary shares: `--data-dir` is
// accepted for `--data_dir` (dashes in flag names become underscores), and `--help` lists only
// the flags declared in files whose path contains one of `help_files`. Returns the positional
// arguments, argv[0] first.
std::vector<std::string> ParseFlags(int argc, char** argv, absl::string_view usage,
                                    std::vector<std::string> help_files);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_FLAGS_H_
