#ifndef SCANFORGE_SERVICES_SCANPLAN_ADAPTER_SCANPLAN_COMMAND_H_
#define SCANFORGE_SERVICES_SCANPLAN_ADAPTER_SCANPLAN_COMMAND_H_

namespace scanforge {

// `scanforge scanplan --plan=FILE --out=DIR [--stations=FILE]`: the scanplan service offline.
// Arguments after the command name, argv[0] = "scanforge scanplan"; returns the exit code (2 for
// a usage error or bad input, 1 for a failure).
int RunScanplanCommand(int argc, char** argv);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_ADAPTER_SCANPLAN_COMMAND_H_
