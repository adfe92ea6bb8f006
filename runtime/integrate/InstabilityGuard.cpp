// Instability guard: single-particle critical-step estimate and the stop message.
#include "integrate/InstabilityGuard.h"

#include "particles/ParticleStore.h"
#include "vbox_kernel.h"

#include <cmath>
#include <cstdio>

namespace vbox {

double particleCriticalStep(const ParticleStore &p, std::size_t i, double overlap) {
  double k;
  if (p.model[i] == VBOX_MODEL_HERTZ) {
    double r = p.radius[i];
    double u = overlap > 0.0 ? overlap : 0.01 * r;
    double hn = 2.0 * p.shear[i] * std::sqrt(2.0 * r) / (3.0 * (1.0 - p.poiss[i]));
    k = 1.5 * hn * std::sqrt(u);
  } else {
    k = p.kn[i];
  }
  return k > 0.0 ? std::sqrt(p.mass[i] / k) : INFINITY;
}

std::string instabilityMessage(const ParticleStore &p, uint64_t step, int64_t code,
                               std::size_t particle, double dt) {
  const char *what = code == VBOX_GUARD_NOT_FINITE ? "position or velocity is not finite (NaN or Inf)"
                     : code == VBOX_GUARD_OVERLAP ? "overlap exceeds half the smaller radius"
                                                  : "kinetic energy grows without energy input";
  double crit = particleCriticalStep(p, particle, p.model[particle] == VBOX_MODEL_HERTZ
                                                       ? 0.5 * p.radius[particle]
                                                       : 0.0);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "instability at step %llu: particle id %llu at (%g, %g): %s; likely cause: the "
                "time step DT = %g s against the critical time step of about %g s "
                "(sqrt(m/k) of this particle); lower DT or use SET FRAC",
                static_cast<unsigned long long>(step),
                static_cast<unsigned long long>(p.id[particle]), p.x[particle], p.y[particle],
                what, dt, crit);
  return buf;
}

} // namespace vbox
