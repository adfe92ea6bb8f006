// StepBar: the live or logged progress line (StepBar.h).
#include "progress/StepBar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace vbox::progress {

StepBarMode stepBarModeFor(int fd, bool quiet) {
  if (quiet)
    return StepBarMode::Quiet;
  return ::isatty(fd) ? StepBarMode::Live : StepBarMode::Log;
}

StepBar::StepBar(StepBarMode mode)
    : StepBar(
          mode,
          [](std::string_view s) {
            std::fwrite(s.data(), 1, s.size(), stderr);
            std::fflush(stderr);
          },
          [] {
            using namespace std::chrono;
            return duration<double>(steady_clock::now().time_since_epoch()).count();
          }) {}

StepBar::StepBar(StepBarMode mode, Sink sink, Clock clock)
    : mode_(mode), sink_(std::move(sink)), clock_(std::move(clock)) {}

void StepBar::beginPhase(std::string name, std::uint64_t step) {
  if (lineOpen_)
    endPhase(step);
  phase_ = std::move(name);
  phaseStep_ = step;
  phaseStart_ = clock_();
  lastDraw_ = -1e300;
}

std::string StepBar::formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0)
    return "--";
  auto total = static_cast<long long>(std::llround(seconds));
  char buf[32];
  if (total >= 3600)
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", total / 3600, total / 60 % 60, total % 60);
  else
    std::snprintf(buf, sizeof buf, "%lld:%02lld", total / 60, total % 60);
  return buf;
}

std::string StepBar::line(std::uint64_t step, double fraction, double now) const {
  fraction = std::clamp(fraction, 0.0, 1.0);
  double elapsed = now - phaseStart_;
  double stepsDone = static_cast<double>(step - std::min(step, phaseStep_));
  double rate = elapsed > 0 ? stepsDone / elapsed : 0;
  double eta = fraction > 0 && elapsed > 0 ? elapsed * (1 - fraction) / fraction : -1;
  char buf[192];
  std::snprintf(buf, sizeof buf, "%s  step %llu  %5.1f%%  %.0f steps/s  ETA %s", phase_.c_str(),
                static_cast<unsigned long long>(step), 100 * fraction, rate, formatDuration(eta).c_str());
  return buf;
}

void StepBar::report(std::uint64_t step, double fractionDone) {
  if (mode_ == StepBarMode::Quiet)
    return;
  double now = clock_();
  if (mode_ == StepBarMode::Log) {
    sink_(line(step, fractionDone, now) + "\n");
    return;
  }
  // A terminal redraws at most ten times a second, and always at 100 %.
  if (now - lastDraw_ < 0.1 && fractionDone < 1)
    return;
  lastDraw_ = now;
  sink_("\r" + line(step, fractionDone, now) + "\x1b[K");
  lineOpen_ = true;
}

void StepBar::endPhase(std::uint64_t) {
  if (mode_ == StepBarMode::Live && lineOpen_)
    sink_("\n");
  lineOpen_ = false;
}

} // namespace vbox::progress
