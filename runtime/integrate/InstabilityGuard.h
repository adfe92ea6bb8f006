// Instability guard messages (issue 3, PHYSICS.md §9): what went wrong, where, and the likely cause.
#ifndef VBOX_INTEGRATE_INSTABILITYGUARD_H
#define VBOX_INTEGRATE_INSTABILITYGUARD_H

#include <cstdint>
#include <string>

namespace vbox {

class ParticleStore;

/// A rough single-particle critical step sqrt(m/k) of particle i, s: linear k = k_n, Hertz
/// the tangent stiffness 1.5 h_n U^{1/2} against a like ball at overlap `overlap` (or 1 % of
/// R when no overlap is known), PHYSICS §9.
double particleCriticalStep(const ParticleStore &p, std::size_t i, double overlap);

/// The message of an instability stop: step, particle id and position, what went wrong
/// (guard code of vbox_kernel.h, or 3 for kinetic-energy growth), and the time step
/// against the critical estimate.
std::string instabilityMessage(const ParticleStore &p, uint64_t step, int64_t code,
                               std::size_t particle, double dt);

} // namespace vbox

#endif
