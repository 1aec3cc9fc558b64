#ifndef SCANFORGE_COMMON_CLI_TERMINAL_H_
#define SCANFORGE_COMMON_CLI_TERMINAL_H_

#include <cstdio>
#include <string>

#include "absl/strings/string_view.h"

namespace scanforge::cli {

// Whether `stream` is a terminal, where progress may be redrawn in place; in a pipe or a log
// file, redrawn lines would be noise.
bool IsTty(FILE* stream);

// A bar of `width` cells filled to `fraction` (clamped to 0..1), e.g. "[#####     ]".
std::string ProgressBar(double fraction, int width);

// ANSI: move the cursor up `lines` lines, to redraw them.
std::string CursorUp(int lines);

// ANSI: return to the start of the line and clear it.
inline constexpr char kClearLine[] = "\r\x1b[2K";

// An offline command's progress on stderr: on a terminal one line redrawn in place (phase, bar,
// message), elsewhere a line per phase as it starts. Its operator() is a job monitor's
// `progress`; End() finishes the redrawn line.
class PhaseProgress {
 public:
  PhaseProgress() : tty_(IsTty(stderr)) {}
  void operator()(absl::string_view phase, double fraction, const std::string& message);
  void End() const;

 private:
  bool tty_;
  std::string last_phase_;
};

}  // namespace scanforge::cli

#endif  // SCANFORGE_COMMON_CLI_TERMINAL_H_
