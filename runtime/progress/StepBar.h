// SET STEPBAR progress (ARCHITECTURE.md §4): a live line on a terminal, a plain line every STEPBAR
// steps in a batch log, nothing with --quiet.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace vbox::progress {

enum class StepBarMode { Live, Log, Quiet };

/// Live when `fd` is a terminal, else Log; Quiet when `quiet`.
StepBarMode stepBarModeFor(int fd, bool quiet);

/// The run loop calls report() every STEPBAR steps (SET STEPBAR, default 1000) with the step and
/// the fraction of the phase done (CYC: steps done / steps asked; IMPLE: distance moved / XMOVE).
/// Live mode rewrites one line ("\r...\x1b[K") and draws at most ten times a second; Log mode
/// writes one line per call. Both give the phase, step, percent, steps/s and the ETA.
class StepBar {
public:
  using Sink = std::function<void(std::string_view)>;
  using Clock = std::function<double()>; ///< seconds, monotonic

  /// Writes to stderr with the steady clock.
  explicit StepBar(StepBarMode mode);
  /// For tests: any sink and clock.
  StepBar(StepBarMode mode, Sink sink, Clock clock);

  void beginPhase(std::string name, std::uint64_t step);
  void report(std::uint64_t step, double fractionDone);
  /// Ends the live line (a newline) so later messages start on a fresh line.
  void endPhase(std::uint64_t step);

  /// "1:02:03", "4:05" (m:ss under an hour), "--" when unknown.
  static std::string formatDuration(double seconds);

private:
  std::string line(std::uint64_t step, double fraction, double now) const;

  StepBarMode mode_;
  Sink sink_;
  Clock clock_;
  std::string phase_;
  std::uint64_t phaseStep_ = 0;
  double phaseStart_ = 0;
  double lastDraw_ = -1e300;
  bool lineOpen_ = false;
};

} // namespace vbox::progress
