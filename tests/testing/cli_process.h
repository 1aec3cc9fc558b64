#ifndef SCANFORGE_TESTS_TESTING_CLI_PROCESS_H_
#define SCANFORGE_TESTS_TESTING_CLI_PROCESS_H_

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

namespace scanforge {

// One run of a command in a child process: how it ended and its peak resident set, the figure
// the memory tests compare (a forked child's ru_maxrss counts that process alone).
struct ProcessRun {
  bool ok = false;    // exited with status 0
  long peak_mib = 0;  // ru_maxrss, in MiB
};

// Runs `argv` (argv[0] the program's path) with stdout written to `stdout_path` (or discarded
// when empty) and stderr discarded.
inline ProcessRun RunProcess(const std::vector<std::string>& argv,
                             const std::string& stdout_path = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    const char* out = stdout_path.empty() ? "/dev/null" : stdout_path.c_str();
    if (freopen(out, "w", stdout) == nullptr || freopen("/dev/null", "w", stderr) == nullptr) {
      _exit(126);
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  struct rusage usage {};
  if (pid < 0 || wait4(pid, &status, 0, &usage) < 0) return ProcessRun{};
  return ProcessRun{WIFEXITED(status) && WEXITSTATUS(status) == 0, usage.ru_maxrss / 1024};
}

}  // namespace scanforge

#endif  // SCANFORGE_TESTS_TESTING_CLI_PROCESS_H_
