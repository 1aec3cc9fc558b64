#ifndef SCANFORGE_TOOLS_SIMULATE_SIMULATE_FLAGS_H_
#define SCANFORGE_TOOLS_SIMULATE_SIMULATE_FLAGS_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "common/cli/flag_set.h"
#include "tools/simulate/ground_truth.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {

// What the command line of `scanforge simulate` / `scanforge-simulate` sets.
struct SimulateFlags {
  std::string out_dir;
  // Points file: a format of common/formats/registry.h (e57, what ingest takes first, ptx, las,
  // ply, pcd, xyz), sfb (the simulator's own raw columns), or none (ground truth only).
  std::string format = "e57";
  SurveyOptions survey;
  GroundTruthOptions ground_truth;
};

// The command's flags (cli::FlagSet), bound to `flags`, whose values when bound are the
// defaults --help shows. `program` names the command in --help and errors ("scanforge
// simulate"). Values are checked as they are parsed, so a bad one is a usage error naming its
// flag. --layout sets the fixtures only (layouts.h), so it combines with every other flag in
// any order.
cli::FlagSet SimulateFlagSet(absl::string_view program, SimulateFlags* flags);

// What a parse cannot check flag by flag: no positional arguments, --out given.
absl::Status CheckSimulateCommandLine(const std::vector<std::string>& args,
                                      const SimulateFlags& flags);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SIMULATE_FLAGS_H_
