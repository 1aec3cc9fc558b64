#ifndef SCANFORGE_COMMON_CLI_TERMINAL_H_
#define SCANFORGE_COMMON_CLI_TERMINAL_H_

#include <cstdio>
#include <string>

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

}  // namespace scanforge::cli

#endif  // SCANFORGE_COMMON_CLI_TERMINAL_H_
