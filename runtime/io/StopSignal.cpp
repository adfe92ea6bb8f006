// The stop flag and its signal handlers (StopSignal.h).
#include "io/StopSignal.h"

#include <csignal>
#include <cstring>

namespace vbox::io {

namespace {

volatile std::sig_atomic_t gReceived = 0;
constexpr int kSignals[] = {SIGTERM, SIGINT, SIGXCPU};
struct sigaction gPrevious[3];
bool gInstalled = false;

extern "C" void onStopSignal(int signal) {
  if (gReceived != 0) {
    // Second signal: give up the graceful stop.
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  gReceived = signal;
}

} // namespace

void installStopHandlers() {
  if (gInstalled)
    return;
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (int k = 0; k < 3; ++k)
    sigaction(kSignals[k], &sa, &gPrevious[k]);
  gInstalled = true;
}

void removeStopHandlers() {
  if (!gInstalled)
    return;
  for (int k = 0; k < 3; ++k)
    sigaction(kSignals[k], &gPrevious[k], nullptr);
  gInstalled = false;
}

int stopSignalReceived() { return gReceived; }

void clearStopSignal() { gReceived = 0; }

const char *stopSignalName(int signal) {
  switch (signal) {
  case SIGTERM: return "SIGTERM";
  case SIGINT: return "SIGINT";
  case SIGXCPU: return "SIGXCPU";
  default: return "a signal";
  }
}

std::string resumeHint(int signal, unsigned long long step, const std::string &savPath) {
  return std::string("stopped by ") + stopSignalName(signal) + " at step " + std::to_string(step) + "; checkpoint " +
         savPath + " written.\nTo continue, start a script with: RES " + savPath;
}

} // namespace vbox::io
