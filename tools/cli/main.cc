// scanforge: the command-line tool. `scanforge <command> [flags] [args]`: the client and server
// commands of tools/cli, and each service's own command from its definition.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/cli/command_errors.h"
#include "services/all_services.h"
#include "tools/cli/commands.h"
#include "tools/simulate/simulate_command.h"

namespace {

struct Command {
  std::string name;
  std::string summary;
  int (*run)(int argc, char** argv);
};

std::vector<Command> Commands() {
  std::vector<Command> commands = {
      {"serve", "run gateway, store and workers in one process (the embedded default)",
       scanforge::cli::RunServeCommand},
      {"upload", "upload files as blobs; prints <blob_id>\\t<file> per file",
       scanforge::cli::RunUploadCommand},
      {"submit", "submit a job (--kind, --params JSON); prints its id",
       scanforge::cli::RunSubmitCommand},
      {"jobs", "list jobs, or show one as JSON", scanforge::cli::RunJobsCommand},
      {"watch", "follow jobs live until they finish, or every job event",
       scanforge::cli::RunWatchCommand},
      {"fetch", "download a job's results (or one blob) into a directory",
       scanforge::cli::RunFetchCommand},
      {"cancel", "cancel jobs", scanforge::cli::RunCancelCommand},
      {"health", "check that a gateway is serving", scanforge::cli::RunHealthCommand},
      {"process", "upload files and run the pipeline on them in one step; fetch the results",
       scanforge::cli::RunProcessCommand},
  };
  for (const scanforge::ServiceDefinition& service : scanforge::AllServices().services()) {
    if (service.command.has_value()) {
      commands.push_back({service.command->name, service.command->summary, service.command->run});
    }
  }
  commands.push_back({"clean", "clean a region of a survey by hand; undo or list cleanings",
                      scanforge::cli::RunCleanCommand});
  commands.push_back({"export",
                      "write a stored survey, less cleaned and moving points, to a file (offline)",
                      scanforge::cli::RunExportCommand});
  commands.push_back({"simulate", "simulate a TLS survey of a warehouse with ground truth",
                      scanforge::simulate::RunSimulateCommand});
  return commands;
}

void PrintCommands(FILE* out, const std::vector<Command>& commands) {
  std::fprintf(out,
               "scanforge: upload TLS surveys, run the pipeline, fetch deliverables.\n\n"
               "Usage: scanforge <command> [flags] [args]\n\nCommands:\n");
  for (const Command& command : commands) {
    std::fprintf(out, "  %-9s %s\n", command.name.c_str(), command.summary.c_str());
  }
  std::fprintf(out, "\nscanforge <command> --help shows a command's usage and flags.\n");
}

const Command* Find(const std::vector<Command>& commands, const char* name) {
  for (const Command& command : commands) {
    if (command.name == name) return &command;
  }
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<Command> commands = Commands();
  if (argc < 2) {
    PrintCommands(stderr, commands);
    return scanforge::cli::kExitUsage;
  }
  const bool help = std::strcmp(argv[1], "help") == 0;
  if (help && argc == 3 && Find(commands, argv[2]) != nullptr) {
    // `scanforge help <command>` is `scanforge <command> --help`.
    std::string program = std::string("scanforge ") + argv[2];
    char help_flag[] = "--help";
    char* help_argv[] = {program.data(), help_flag, nullptr};
    return Find(commands, argv[2])->run(2, help_argv);
  }
  if (help || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    PrintCommands(stdout, commands);
    return 0;
  }
  if (const Command* command = Find(commands, argv[1]); command != nullptr) {
    std::string program = std::string("scanforge ") + argv[1];
    argv[1] = program.data();
    return command->run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "scanforge: unknown command '%s'\n\n", argv[1]);
  PrintCommands(stderr, commands);
  return scanforge::cli::kExitUsage;
}
