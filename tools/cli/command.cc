#include "tools/cli/command.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "absl/flags/commandlineflag.h"
#include "absl/flags/reflection.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/util/flags.h"

namespace scanforge::cli {
namespace {

bool BelongsTo(const absl::CommandLineFlag& flag, const CommandSpec& spec) {
  const std::string file = flag.Filename();
  // Abseil's own flags (--flagfile, --fromenv, ...) apply to every command.
  if (absl::StrContains(file, "absl/flags/")) return true;
  for (const std::string& own : spec.flag_files) {
    if (absl::EndsWith(file, own)) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> ParseCommandLine(int argc, char** argv, const CommandSpec& spec) {
  std::vector<std::string> args =
      ParseFlags(argc, argv,
                 // Abseil puts argv[0], "scanforge <name>", and a colon before this.
                 absl::StrCat(spec.summary, "\n\nUsage: scanforge ", spec.name, " ", spec.usage),
                 spec.flag_files);
  // This Abseil cannot tell whether a flag was given, only whether it differs from its default;
  // a foreign flag given its default value changes nothing, so letting it pass is harmless.
  for (const auto& [name, flag] : absl::GetAllFlags()) {
    if (flag->CurrentValue() != flag->DefaultValue() && !BelongsTo(*flag, spec)) {
      std::exit(UsageError(spec.name, absl::StrCat("--", name, " does not apply to this command")));
    }
  }
  args.erase(args.begin());
  return args;
}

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
