#include "common/cli/flag_set.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/util/numbers.h"

namespace scanforge::cli {
namespace {

constexpr int kExitUsage = 2;

absl::Status BadValue(absl::string_view name, absl::string_view value, absl::string_view want) {
  return absl::InvalidArgumentError(absl::StrCat("--", name, "=", value, ": not ", want));
}

absl::StatusOr<bool> ParseBool(absl::string_view value) {
  const std::string lower = absl::AsciiStrToLower(value);
  if (lower == "true" || lower == "1" || lower == "yes") return true;
  if (lower == "false" || lower == "0" || lower == "no") return false;
  return absl::InvalidArgumentError("not true or false");
}

// Wraps `doc` at 100 columns with a hanging indent.
void AppendWrapped(std::string& out, absl::string_view doc, size_t indent) {
  size_t column = indent;
  out.append(indent, ' ');
  for (absl::string_view word : absl::StrSplit(doc, ' ', absl::SkipEmpty())) {
    if (column > indent && column + 1 + word.size() > 100) {
      out += "\n";
      out.append(indent, ' ');
      column = indent;
    } else if (column > indent) {
      out += " ";
      ++column;
    }
    absl::StrAppend(&out, word);
    column += word.size();
  }
  out += "\n";
}

}  // namespace

ParsedCommandLine ParsedCommandLine::Run(std::vector<std::string> args) {
  ParsedCommandLine line;
  line.args_ = std::move(args);
  return line;
}

ParsedCommandLine ParsedCommandLine::Exit(int code) {
  ParsedCommandLine line;
  line.done_ = true;
  line.exit_code_ = code;
  return line;
}

std::string NormalizeFlagName(absl::string_view name) {
  std::string out(name);
  std::replace(out.begin(), out.end(), '-', '_');
  return out;
}

FlagSet::FlagSet(CommandHelp help) : help_(std::move(help)) {}

void FlagSet::Group(absl::string_view title) { group_ = std::string(title); }

void FlagSet::Add(absl::string_view name, std::string* target, absl::string_view doc) {
  Add(name,
      Custom{.value_name = "S",
             .default_text = target->empty() ? "" : absl::StrCat("\"", *target, "\""),
             .set =
                 [target](absl::string_view value) {
                   *target = std::string(value);
                   return absl::OkStatus();
                 }},
      doc);
}

void FlagSet::Add(absl::string_view name, bool* target, absl::string_view doc) {
  Add(name,
      Custom{.value_name = "",
             .default_text = *target ? "true" : "",
             .is_bool = true,
             .set = [target, flag = std::string(name)](absl::string_view value) -> absl::Status {
               absl::StatusOr<bool> parsed = ParseBool(value);
               if (!parsed.ok()) return BadValue(flag, value, "true or false");
               *target = *parsed;
               return absl::OkStatus();
             }},
      doc);
}

void FlagSet::Add(absl::string_view name, int64_t* target, absl::string_view doc) {
  Add(name,
      Custom{.value_name = "N",
             .default_text = absl::StrCat(*target),
             .set = [target, flag = std::string(name)](absl::string_view value) -> absl::Status {
               if (!ParseNumber(value, target)) return BadValue(flag, value, "an integer");
               return absl::OkStatus();
             }},
      doc);
}

void FlagSet::Add(absl::string_view name, int32_t* target, absl::string_view doc) {
  Add(name,
      Custom{.value_name = "N",
             .default_text = absl::StrCat(*target),
             .set = [target, flag = std::string(name)](absl::string_view value) -> absl::Status {
               int64_t wide;
               if (!ParseNumber(value, &wide) || wide < INT32_MIN || wide > INT32_MAX) {
                 return BadValue(flag, value, "a 32-bit integer");
               }
               *target = static_cast<int32_t>(wide);
               return absl::OkStatus();
             }},
      doc);
}

void FlagSet::Add(absl::string_view name, double* target, absl::string_view doc) {
  Add(name,
      Custom{.value_name = "X",
             .default_text = absl::StrCat(*target),
             .set = [target, flag = std::string(name)](absl::string_view value) -> absl::Status {
               if (!ParseNumber(value, target)) return BadValue(flag, value, "a number");
               return absl::OkStatus();
             }},
      doc);
}

void FlagSet::Add(absl::string_view name, std::vector<std::string>* target, absl::string_view doc) {
  // The bound value is the default until the flag is first given; later uses add to the list.
  auto given = std::make_shared<bool>(false);
  Add(name,
      Custom{.value_name = "A,B",
             .default_text = absl::StrJoin(*target, ","),
             .set =
                 [target, given](absl::string_view value) {
                   if (!*given) target->clear();
                   *given = true;
                   for (absl::string_view item : absl::StrSplit(value, ',', absl::SkipEmpty())) {
                     target->emplace_back(item);
                   }
                   return absl::OkStatus();
                 }},
      doc);
}

void FlagSet::Add(absl::string_view name, Custom flag, absl::string_view doc) {
  flags_.push_back(Flag{.name = NormalizeFlagName(name),
                        .doc = std::string(doc),
                        .group = group_,
                        .custom = std::move(flag)});
}

void FlagSet::Alias(absl::string_view alias, absl::string_view name) {
  aliases_[NormalizeFlagName(alias)] = NormalizeFlagName(name);
}

const FlagSet::Flag* FlagSet::Find(absl::string_view name) const {
  std::string key = NormalizeFlagName(name);
  if (auto it = aliases_.find(key); it != aliases_.end()) key = it->second;
  for (const Flag& flag : flags_) {
    if (flag.name == key) return &flag;
  }
  return nullptr;
}

std::vector<std::string> FlagSet::names() const {
  std::vector<std::string> names;
  for (const Flag& flag : flags_) names.push_back(flag.name);
  return names;
}

bool FlagSet::WasSet(absl::string_view name) const {
  const Flag* flag = Find(name);
  return flag != nullptr && std::find(set_.begin(), set_.end(), flag->name) != set_.end();
}

absl::StatusOr<std::vector<std::string>> FlagSet::ParseArgs(
    const std::vector<std::string>& args) const {
  set_.clear();
  std::vector<std::string> positional;
  bool flags_ended = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (flags_ended || arg.size() < 2 || arg[0] != '-' || arg == "-") {
      positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      flags_ended = true;
      continue;
    }
    if (arg == "-h" || arg == "--help" || arg == "-help") {
      return absl::CancelledError(kHelpRequested);
    }
    absl::string_view body = arg;
    body.remove_prefix(absl::StartsWith(body, "--") ? 2 : 1);
    const size_t equals = body.find('=');
    const absl::string_view name = body.substr(0, equals);
    std::optional<std::string> value;
    if (equals != absl::string_view::npos) value = std::string(body.substr(equals + 1));

    const Flag* flag = Find(name);
    if (flag == nullptr && !value.has_value() && absl::StartsWith(name, "no")) {
      // --noflag for a boolean.
      const Flag* negated = Find(name.substr(2));
      if (negated != nullptr && negated->custom.is_bool) {
        if (absl::Status s = negated->custom.set("false"); !s.ok()) return s;
        set_.push_back(negated->name);
        continue;
      }
    }
    if (flag == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat("--", name, ": no such flag for scanforge ", help_.name));
    }
    if (!value.has_value()) {
      if (flag->custom.is_bool) {
        value = "true";
      } else if (i + 1 < args.size()) {
        value = args[++i];
      } else {
        return absl::InvalidArgumentError(absl::StrCat("--", flag->name, ": needs a value"));
      }
    }
    if (absl::Status s = flag->custom.set(*value); !s.ok()) return s;
    set_.push_back(flag->name);
  }
  return positional;
}

ParsedCommandLine FlagSet::Parse(int argc, char** argv) const {
  const std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  absl::StatusOr<std::vector<std::string>> parsed = ParseArgs(args);
  if (parsed.ok()) return ParsedCommandLine::Run(*std::move(parsed));
  if (absl::IsCancelled(parsed.status()) && parsed.status().message() == kHelpRequested) {
    std::fputs(Help().c_str(), stdout);
    return ParsedCommandLine::Exit(0);
  }
  std::fprintf(stderr, "%s: %s\nSee: %s --help\n", help_.name.c_str(),
               std::string(parsed.status().message()).c_str(), help_.name.c_str());
  return ParsedCommandLine::Exit(kExitUsage);
}

std::string FlagSet::Help() const {
  std::string out = absl::StrCat(help_.name, ": ", help_.summary, "\n\nUsage: ", help_.name, " ",
                                 help_.usage, "\n");
  if (!help_.details.empty()) absl::StrAppend(&out, "\n", help_.details, "\n");
  std::string group = "\x01";
  for (const Flag& flag : flags_) {
    if (flag.group != group) {
      group = flag.group;
      absl::StrAppend(&out, "\n", group.empty() ? "Flags" : group, ":\n");
    }
    std::string head = absl::StrCat("  --", flag.name);
    if (!flag.custom.is_bool) absl::StrAppend(&head, "=", flag.custom.value_name);
    for (const auto& [alias, name] : aliases_) {
      if (name == flag.name) absl::StrAppend(&head, " (or --", alias, ")");
    }
    std::string doc = flag.doc;
    if (!flag.custom.default_text.empty()) {
      absl::StrAppend(&doc, " [default: ", flag.custom.default_text, "]");
    }
    absl::StrAppend(&out, head, "\n");
    AppendWrapped(out, doc, 6);
  }
  if (!help_.example.empty()) absl::StrAppend(&out, "\nExample:\n  ", help_.example, "\n");
  return out;
}

}  // namespace scanforge::cli
