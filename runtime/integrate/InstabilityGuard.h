// Instability guard messages (issue 3, PHYSICS.md §9): what went wrong, where, and the likely cause.
#ifndef VBOX_INTEGRATE_INSTABILITYGUARD_H
#define VBOX_INTEGRATE_INSTABILITYGUARD_H

#include <cstdint>
#include <string>

namespace vbox {

class ParticleStore;

/// Guard code for energy created from nothing (beside the kernels' VBOX_GUARD_* codes).
inline constexpr int64_t kGuardKineticGrowth = 3;

/// The message of an instability stop: step, particle id and position, what went wrong
/// (a VBOX_GUARD_* code or kGuardKineticGrowth), and DT against `criticalStep`, the PFC
/// estimate of the last good state (stability/CriticalTimeStep.h).
std::string instabilityMessage(const ParticleStore &p, uint64_t step, int64_t code,
                               std::size_t particle, double dt, double criticalStep);

} // namespace vbox

#endif
