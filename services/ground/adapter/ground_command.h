#ifndef SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_COMMAND_H_
#define SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_COMMAND_H_

namespace scanforge {

// `scanforge ground (FILE... | --survey=ID) --out=DIR`: the ground service run offline.
// Arguments after the command name, argv[0] = "scanforge ground"; returns the exit code.
int RunGroundCommand(int argc, char** argv);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_COMMAND_H_
