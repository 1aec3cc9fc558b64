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

}  // namespace scanforge::cli
