// Instability guard: the deep-contact verdict, the record of physical deep contacts, and the
// messages (stop, one-time warning, summary line).
#include "integrate/InstabilityGuard.h"

#include "particles/ParticleStore.h"
#include "vbox_kernel.h"

#include <algorithm>
#include <cstdio>

namespace vbox {

DeepVerdict judgeDeepContact(const DeepContact &c) {
  if (!(c.overlapRatio > kDeepOverlapRatio))
    return DeepVerdict::NotDeep;
  if (c.overlapRatio + c.closingRatio >= kCrossingOverlapRatio)
    return DeepVerdict::CentresCrossing;
  return c.closingRatio > kFastClosingRatio && c.dt > c.localLimit ? DeepVerdict::StepTooLarge
                                                                    : DeepVerdict::Physical;
}

bool DeepOverlapLog::recordPhysical(uint64_t a, uint64_t b, double stepRatio) {
  bool first = seen_.empty();
  if (seen_.insert({std::min(a, b), std::max(a, b)}).second)
    ++report_.contacts;
  report_.largestStepRatio = std::max(report_.largestStepRatio, stepRatio);
  return first;
}

void DeepOverlapLog::observeDepth(double ratio, uint64_t step, uint64_t id) {
  if (ratio > report_.deepestRatio) {
    report_.deepestRatio = ratio;
    report_.deepestStep = step;
    report_.deepestId = id;
  }
}

std::string deepOverlapWarning(uint64_t step, uint64_t id, const DeepContact &c) {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "step %llu: particle id %llu overlaps a neighbour by %.2f of the smaller radius "
                "(closing %.2f of it per step); DT = %g s is %.2f of the guaranteed stable step "
                "of the particles involved, so this is a physically deep contact (a violent "
                "impact or a heavy load), not a numerical instability: the run goes on and its "
                "summary counts such contacts. A loose generated pack collapsing under gravity "
                "drops particles hundreds of metres: generate lower or in stages, or settle in "
                "stages, to avoid it; a smaller DT resolves the impacts better",
                static_cast<unsigned long long>(step), static_cast<unsigned long long>(id),
                c.overlapRatio, c.closingRatio, c.dt, c.dt / c.localLimit);
  return buf;
}

std::string wallCrossingWarning(uint64_t step, uint64_t id, int64_t wall, double dt) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "step %llu: particle id %llu passed through wall %lld: it touched the wall's "
                "active side and one step later (DT = %g s) its centre is behind the wall, where "
                "the one-sided wall no longer pushes it, so it is lost to the push; the run goes "
                "on and its summary counts such wall crossings: lower DT or slow the wall",
                static_cast<unsigned long long>(step), static_cast<unsigned long long>(id),
                static_cast<long long>(wall), dt);
  return buf;
}

std::string deepOverlapSummary(const DeepOverlapReport &r) {
  if (r.contacts == 0)
    return "";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%llu contacts past R/2, deepest %.2f R at step %llu (particle id "
                "%llu), DT at most %.2f of their guaranteed step",
                static_cast<unsigned long long>(r.contacts), r.deepestRatio,
                static_cast<unsigned long long>(r.deepestStep),
                static_cast<unsigned long long>(r.deepestId), r.largestStepRatio);
  return buf;
}

std::string instabilityMessage(const ParticleStore &p, uint64_t step, int64_t code,
                               std::size_t particle, double dt, const DeepContact &contact,
                               const StepLimits &limits) {
  char what[320];
  if (code == VBOX_GUARD_NOT_FINITE)
    std::snprintf(what, sizeof what, "position or velocity is not finite (NaN or Inf)");
  else if (code == kGuardOverlapCrossing)
    std::snprintf(what, sizeof what,
                  "overlap exceeds half the smaller radius, at %.2f of it, closing %.2f of it "
                  "per step: its centre reaches the other body within a step, which no contact "
                  "law survives (guaranteed stable step of the particles involved at their "
                  "current contacts: %g s)",
                  contact.overlapRatio, contact.closingRatio, contact.localLimit);
  else if (code == kGuardOverlapStep)
    std::snprintf(what, sizeof what,
                  "overlap exceeds half the smaller radius, at %.2f of it, closing %.2f of it "
                  "per step, with DT above %g s, the guaranteed stable step of the particles "
                  "involved at their current contacts",
                  contact.overlapRatio, contact.closingRatio, contact.localLimit);
  else
    std::snprintf(what, sizeof what, "kinetic energy grows without energy input");
  // The last good state can be a loose pack whose contacts have not formed yet, so a deep
  // contact's own limit counts too.
  bool overlap = code == kGuardOverlapCrossing || code == kGuardOverlapStep;
  const char *verdict =
      dt > limits.critical ? "DT exceeds it: lower DT or use SET FRAC"
      : overlap && dt > contact.localLimit
          ? "DT is below it but above the guaranteed step of the particles involved, whose "
            "contacts stiffened since: lower DT or use SET FRAC"
      : dt > limits.guaranteed
          ? "DT lies between the guaranteed step and it: lower DT or use SET FRAC"
          : "DT is below the guaranteed step, so look for overlapping initial particles or an "
            "impact too fast for the stiffness (a loose pack collapsing from high up: generate "
            "lower or settle in stages)";
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "instability at step %llu: particle id %llu at (%g, %g): %s; likely cause: the "
                "time step DT = %g s against the critical time step of about %g s (guaranteed "
                "%g s; PFC estimate min sqrt(m/k) of the last good state with the DAMP factor); "
                "%s",
                static_cast<unsigned long long>(step),
                static_cast<unsigned long long>(p.id[particle]), p.x[particle], p.y[particle],
                what, dt, limits.critical, limits.guaranteed, verdict);
  return buf;
}

} // namespace vbox
