#include "common/util/flags.h"

#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/flags/usage_config.h"
#include "absl/strings/match.h"

namespace scanforge {
namespace {

std::string NormalizeFlag(absl::string_view arg) {
  std::string out(arg);
  if (!absl::StartsWith(arg, "--") || arg == "--") return out;
  const size_t end = std::min(out.find('='), out.size());
  for (size_t i = 2; i < end; ++i) {
    if (out[i] == '-') out[i] = '_';
  }
  return out;
}

}  // namespace

std::vector<std::string> ParseFlags(int argc, char** argv, absl::string_view usage,
                                    std::vector<std::string> help_files) {
  static std::vector<std::string>* files = new std::vector<std::string>();
  *files = std::move(help_files);
  absl::FlagsUsageConfig config;
  config.contains_help_flags = [](absl::string_view path) {
    for (const std::string& file : *files) {
      if (absl::StrContains(path, file)) return true;
    }
    return false;
  };
  config.contains_helpshort_flags = config.contains_help_flags;
  config.normalize_filename = [](absl::string_view path) { return std::string(path); };
  absl::SetFlagsUsageConfig(config);
  absl::SetProgramUsageMessage(usage);

  std::vector<std::string> normalized;
  normalized.reserve(argc);
  bool positional_only = false;
  for (int i = 0; i < argc; ++i) {
    absl::string_view arg = argv[i];
    normalized.push_back(positional_only ? std::string(arg) : NormalizeFlag(arg));
    if (arg == "--") positional_only = true;
  }
  std::vector<char*> pointers;
  for (std::string& arg : normalized) pointers.push_back(arg.data());
  std::vector<char*> rest =
      absl::ParseCommandLine(static_cast<int>(pointers.size()), pointers.data());
  return std::vector<std::string>(rest.begin(), rest.end());
}

}  // namespace scanforge
