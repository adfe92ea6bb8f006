// SIGTERM / SIGINT (bkill, qdel, Ctrl-C): the handler only sets a flag; the run loop polls it,
// writes a checkpoint of the current step and exits telling how to resume (ARCHITECTURE.md §4).
#pragma once

#include <string>

namespace vbox::io {

/// Installs the handlers for SIGTERM and SIGINT (and SIGXCPU, which LSF and SGE send before a
/// CPU-limit kill). A second signal while the first is being handled restores the default action
/// and re-raises it, so a user who presses Ctrl-C twice is never stuck.
void installStopHandlers();

/// Restores the handlers that were active before installStopHandlers().
void removeStopHandlers();

/// The signal number received, or 0. Async-signal-safe; cheap enough to poll every step.
int stopSignalReceived();

/// Forgets a received signal (tests; a driver that handled it).
void clearStopSignal();

/// "SIGTERM", "SIGINT", ...
const char *stopSignalName(int signal);

/// The message after the stop checkpoint is written, e.g.
///   "stopped by SIGTERM at step 12000; checkpoint data/0000012000.sav written.
///    To continue, start a script with: RES data/0000012000.sav"
std::string resumeHint(int signal, unsigned long long step, const std::string &savPath);

} // namespace vbox::io
