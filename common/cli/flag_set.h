#ifndef SCANFORGE_COMMON_CLI_FLAG_SET_H_
#define SCANFORGE_COMMON_CLI_FLAG_SET_H_

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge::cli {

// What --help says about a command, besides its flags.
struct CommandHelp {
  std::string name;          // as typed: "ground" (shown as "scanforge ground"), or a binary's name
  std::string summary;       // one line
  std::string usage;         // what follows the name: "FILE... --out=DIR [flags]"
  std::string details = {};  // paragraphs after the usage; may be empty
  std::string example = {};  // one command line; may be empty
};

// How a command's flag parse ended: with its positional arguments, or with an exit code (0 after
// --help, 2 after a usage error) once the help or the error has been printed.
class ParsedCommandLine {
 public:
  static ParsedCommandLine Run(std::vector<std::string> args);
  static ParsedCommandLine Exit(int code);

  bool done() const { return done_; }
  int exit_code() const { return exit_code_; }
  const std::vector<std::string>& args() const { return args_; }

 private:
  bool done_ = false;
  int exit_code_ = 0;
  std::vector<std::string> args_;
};

// One command's own flags, bound to the fields they set. Nothing is global: each command builds
// its set, so --help lists that command's flags only and a flag of another command is an error.
// Flags are `--name=value` or `--name value`, booleans also `--name` and `--noname`; dashes and
// underscores in names are the same; `--` ends the flags. A target's value when it is bound is
// the default --help shows.
class FlagSet {
 public:
  explicit FlagSet(CommandHelp help);

  // Starts a titled group in --help ("Connection", "Data"), for the flags bound after it.
  void Group(absl::string_view title);

  void Add(absl::string_view name, std::string* target, absl::string_view doc);
  void Add(absl::string_view name, bool* target, absl::string_view doc);
  void Add(absl::string_view name, int32_t* target, absl::string_view doc);
  void Add(absl::string_view name, int64_t* target, absl::string_view doc);
  void Add(absl::string_view name, double* target, absl::string_view doc);
  // A comma-separated list; given more than once, the lists add up.
  void Add(absl::string_view name, std::vector<std::string>* target, absl::string_view doc);

  // A flag with its own setter, for values that are not a plain field (a proto field, a file
  // read into a string). `value_name` is the placeholder in --help ("M", "FILE").
  struct Custom {
    std::string value_name;
    std::string default_text = {};  // shown in --help; empty: none shown
    bool is_bool = false;
    std::function<absl::Status(absl::string_view value)> set = {};
  };
  void Add(absl::string_view name, Custom flag, absl::string_view doc);

  // `alias` means the same as `name` (which must already be bound).
  void Alias(absl::string_view alias, absl::string_view name);

  // Parses argv (argv[0] is the program); prints --help or a usage error itself.
  ParsedCommandLine Parse(int argc, char** argv) const;
  // The same, returning a usage error instead of printing it; --help gives kHelpRequested.
  absl::StatusOr<std::vector<std::string>> ParseArgs(const std::vector<std::string>& args) const;

  std::string Help() const;
  // Whether the last parse set `name` (or one of its aliases).
  bool WasSet(absl::string_view name) const;
  const CommandHelp& help() const { return help_; }
  std::vector<std::string> names() const;

  // The message of the status ParseArgs returns for --help.
  static constexpr absl::string_view kHelpRequested = "help requested";

 private:
  struct Flag {
    std::string name;
    std::string doc;
    std::string group;
    Custom custom;
  };
  const Flag* Find(absl::string_view name) const;

  CommandHelp help_;
  std::string group_;
  std::vector<Flag> flags_;
  std::map<std::string, std::string> aliases_;  // alias -> name
  mutable std::vector<std::string> set_;
};

// "--data-dir" -> "data_dir".
std::string NormalizeFlagName(absl::string_view name);

}  // namespace scanforge::cli

#endif  // SCANFORGE_COMMON_CLI_FLAG_SET_H_
