#include "common/cli/terminal.h"

#include <unistd.h>

#include <algorithm>

#include "absl/strings/str_cat.h"

namespace scanforge::cli {

bool IsTty(FILE* stream) { return isatty(fileno(stream)) == 1; }

std::string ProgressBar(double fraction, int width) {
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width);
  return absl::StrCat("[", std::string(filled, '#'), std::string(width - filled, ' '), "]");
}

std::string CursorUp(int lines) { return lines > 0 ? absl::StrCat("\x1b[", lines, "A") : ""; }

void PhaseProgress::operator()(absl::string_view phase, double fraction,
                               const std::string& message) {
  if (tty_) {
    std::fprintf(stderr, "%s%-20s %s %s", kClearLine, std::string(phase).c_str(),
                 ProgressBar(fraction, 30).c_str(), message.c_str());
  } else if (phase != last_phase_) {
    std::fprintf(stderr, "%s\n", std::string(phase).c_str());
  }
  last_phase_ = std::string(phase);
}

void PhaseProgress::End() const {
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace scanforge::cli
