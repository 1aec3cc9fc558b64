#ifndef SCANFORGE_COMMON_UTIL_SIGNALS_H_
#define SCANFORGE_COMMON_UTIL_SIGNALS_H_

namespace scanforge {

// Blocks SIGTERM and SIGINT in the calling thread and every thread it starts afterwards, so
// that WaitForTerminationSignal can take them synchronously instead of in a signal handler.
// Call first thing in main.
void BlockTerminationSignals();

// Waits for SIGTERM or SIGINT and returns which.
int WaitForTerminationSignal();

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_SIGNALS_H_
