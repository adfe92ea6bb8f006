// formatSummary() and summary.json (RunSummary.h).
#include "progress/RunSummary.h"

#include "io/AtomicFile.h"
#include "progress/StepBar.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace vbox::progress {
namespace {
/// Stable runs of the stability suite stay at or below 0.034 and runs that lost stability
/// sit near 1 (docs/stability.md §4), so a residual above 0.1 says the result is wrong.
constexpr double kUntrustedResidual = 0.1;
} // namespace

double RunSummary::particleStepsPerSecond() const {
  double work = particleSteps ? static_cast<double>(particleSteps) : static_cast<double>(particles) * steps;
  return wallSeconds > 0 ? work / wallSeconds : 0;
}

std::string formatSummary(const RunSummary &s) {
  char buf[512];
  std::string out;
  auto row = [&](const char *name, const std::string &value) {
    std::snprintf(buf, sizeof buf, "  %-18s %s\n", name, value.c_str());
    out += buf;
  };
  auto num = [&](const char *fmt, auto v) {
    std::snprintf(buf, sizeof buf, fmt, v);
    return std::string(buf);
  };
  out += s.stopReason.empty() ? "run finished\n" : "run stopped: " + s.stopReason + "\n";
  row("particles", num("%llu", static_cast<unsigned long long>(s.particles)) +
                       (s.removedParticles ? num("   (%llu left the box)", static_cast<unsigned long long>(s.removedParticles)) : ""));
  row("steps", num("%llu", static_cast<unsigned long long>(s.steps)) + num("   (simulated %g s)", s.simulatedTime));
  if (s.restored)
    row("last good state", num("step %llu, restored and saved; particles, bonds and energy residual are of it",
                               static_cast<unsigned long long>(s.restoredStep)));
  if (s.dtMax > 0)
    row("time step", s.dtMin == s.dtMax ? num("%g s", s.dtLast)
                                        : num("last %g s", s.dtLast) + num(", min %g", s.dtMin) + num(", max %g", s.dtMax));
  row("wall time", StepBar::formatDuration(s.wallSeconds) + num("   (%.3f s, ", s.wallSeconds) +
                       num("%u thread", s.threads) + (s.threads == 1 ? ")" : "s)"));
  row("particle-steps/s", num("%.3g", s.particleStepsPerSecond()));
  row("bonds", num("intact %llu, ", static_cast<unsigned long long>(s.intactBonds)) +
                   num("broken %llu", static_cast<unsigned long long>(s.brokenBonds)));
  row("energy residual", num("%.2e", s.energyResidual) +
                             (s.energyResidual > kUntrustedResidual
                                  ? num("   (above %g: energy does not balance, the run is not trustworthy; "
                                        "lower DT, docs/accuracy.md)",
                                        kUntrustedResidual)
                                  : ""));
  if (s.deepContacts)
    row("deep overlaps", num("%llu contacts past R/2, ", static_cast<unsigned long long>(s.deepContacts)) +
                             num("deepest %.2f R ", s.deepestOverlap) +
                             num("at step %llu ", static_cast<unsigned long long>(s.deepestStep)) +
                             num("(particle id %llu)", static_cast<unsigned long long>(s.deepestId)));
  if (s.wallCrossings)
    row("wall crossings", num("%llu   (particles driven through a wall: the run is not trustworthy; lower DT "
                              "or slow the wall)",
                              static_cast<unsigned long long>(s.wallCrossings)));
  return out;
}

std::string summaryJson(const RunSummary &s) {
  nlohmann::ordered_json j;
  j["script"] = s.script;
  j["particles"] = s.particles;
  j["steps"] = s.steps;
  j["particle_steps"] = s.particleSteps ? s.particleSteps : s.particles * s.steps;
  j["simulated_time_s"] = s.simulatedTime;
  if (s.restored)
    j["restored_step"] = s.restoredStep;
  j["time_step_min_s"] = s.dtMin;
  j["time_step_max_s"] = s.dtMax;
  j["time_step_last_s"] = s.dtLast;
  j["wall_time_s"] = s.wallSeconds;
  j["threads"] = s.threads;
  j["particle_steps_per_s"] = s.particleStepsPerSecond();
  j["bonds_intact"] = s.intactBonds;
  j["bonds_broken"] = s.brokenBonds;
  j["removed_particles"] = s.removedParticles;
  j["energy_residual"] = s.energyResidual;
  j["deep_contacts"] = s.deepContacts;
  j["deepest_overlap_ratio"] = s.deepestOverlap;
  j["deepest_overlap_step"] = s.deepestStep;
  j["deepest_overlap_id"] = s.deepestId;
  j["wall_crossings"] = s.wallCrossings;
  j["exit_code"] = s.exitCode;
  j["stop_reason"] = s.stopReason;
  return j.dump(2) + "\n";
}

io::IoStatus writeSummaryJson(const RunSummary &s, const std::string &path) {
  return io::writeFileAtomically(path, summaryJson(s));
}

} // namespace vbox::progress
