#ifndef SCANFORGE_TOOLS_SIMULATE_SIMULATE_FLAGS_H_
#define SCANFORGE_TOOLS_SIMULATE_SIMULATE_FLAGS_H_

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "tools/simulate/ground_truth.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {

// The command line of `scanforge simulate` / `scanforge-simulate`. Parsed by hand rather than
// with absl flags: those are process-wide, and inside the scanforge binary names like --out
// already belong to other commands.
struct SimulateFlags {
  bool help = false;
  std::string out_dir;
  // Points file: a format of common/formats/registry.h (e57, what ingest takes first, ptx, las,
  // ply, pcd, xyz), sfb (the simulator's own raw columns), or none (ground truth only).
  std::string format = "e57";
  SurveyOptions survey;
  GroundTruthOptions ground_truth;
};

// argv[0] is the program name. Accepts --name=value and --name value, dashes or underscores.
// Errors are usage errors and name the flag.
absl::StatusOr<SimulateFlags> ParseSimulateFlags(int argc, char** argv);
std::string SimulateUsage(absl::string_view program);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SIMULATE_FLAGS_H_
