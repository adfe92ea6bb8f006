// Instability guard: the stop message naming step, particle, cause and the time-step verdict.
#include "integrate/InstabilityGuard.h"

#include "particles/ParticleStore.h"
#include "vbox_kernel.h"

#include <cstdio>

namespace vbox {

std::string instabilityMessage(const ParticleStore &p, uint64_t step, int64_t code,
                               std::size_t particle, double dt, double criticalStep) {
  const char *what =
      code == VBOX_GUARD_NOT_FINITE ? "position or velocity is not finite (NaN or Inf)"
      : code == VBOX_GUARD_OVERLAP
          ? "overlap exceeds half the smaller radius and grew by over a twentieth of it in one step"
          : "kinetic energy grows without energy input";
  const char *verdict = dt > criticalStep ? "DT exceeds it: lower DT or use SET FRAC"
                                          : "DT is below it, so look for overlapping initial "
                                            "particles or an impact too fast for the stiffness";
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "instability at step %llu: particle id %llu at (%g, %g): %s; likely cause: the "
                "time step DT = %g s against the critical time step of about %g s (PFC "
                "estimate min sqrt(m/k) of the last good state); %s",
                static_cast<unsigned long long>(step),
                static_cast<unsigned long long>(p.id[particle]), p.x[particle], p.y[particle],
                what, dt, criticalStep, verdict);
  return buf;
}

} // namespace vbox
