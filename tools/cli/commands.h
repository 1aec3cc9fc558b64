#ifndef SCANFORGE_TOOLS_CLI_COMMANDS_H_
#define SCANFORGE_TOOLS_CLI_COMMANDS_H_

namespace scanforge::cli {

// The client and server commands of `scanforge`, one per <name>_command.cc; the services' own
// commands come from their definitions (services/all_services.h). Each takes the arguments after
// the command name, with argv[0] = "scanforge <name>", and returns the exit code: 0 done,
// 1 failed, 2 usage error.
int RunServeCommand(int argc, char** argv);
int RunUploadCommand(int argc, char** argv);
int RunSubmitCommand(int argc, char** argv);
int RunJobsCommand(int argc, char** argv);
int RunWatchCommand(int argc, char** argv);
int RunFetchCommand(int argc, char** argv);
int RunCancelCommand(int argc, char** argv);
int RunHealthCommand(int argc, char** argv);
int RunExportCommand(int argc, char** argv);
int RunCleanCommand(int argc, char** argv);
int RunProcessCommand(int argc, char** argv);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_COMMANDS_H_
