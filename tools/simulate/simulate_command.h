#ifndef SCANFORGE_TOOLS_SIMULATE_SIMULATE_COMMAND_H_
#define SCANFORGE_TOOLS_SIMULATE_SIMULATE_COMMAND_H_

namespace scanforge::simulate {

// `scanforge simulate` (and the standalone scanforge-simulate): simulates a survey into --out.
// argv[0] is the program name as the user should see it ("scanforge simulate"). Returns the
// exit code: 0 done, 1 failed, 2 usage error.
int RunSimulateCommand(int argc, char** argv);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SIMULATE_COMMAND_H_
