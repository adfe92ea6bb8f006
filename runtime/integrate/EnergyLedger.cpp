// Energy ledger: per-step fold of the kernels' chunk slots, in chunk order (deterministic).
#include "integrate/EnergyLedger.h"

#include "vbox_kernel.h"

#include <cmath>

namespace vbox {

double EnergyLedger::scale() const {
  return kinetic + contactStrain + bondStrain + dissipated() + std::fabs(wallWork) +
         std::fabs(prescribedWork) + std::fabs(commandWork) + std::fabs(gravity - gravityStart);
}

double EnergyLedger::relativeResidual() const {
  double s = scale();
  return s > 0.0 ? residual() / s : 0.0;
}

void EnergyLedger::addStep(const double *chunkSlots, uint64_t nChunks, bool rebase) {
  double before = residual();
  double slot[VBOX_LEDGER_SLOTS] = {};
  for (uint64_t c = 0; c < nChunks; ++c)
    for (int s = 0; s < VBOX_LEDGER_SLOTS; ++s)
      slot[s] += chunkSlots[c * VBOX_LEDGER_SLOTS + s];
  kinetic = slot[VBOX_LEDGER_KINETIC];
  gravity = slot[VBOX_LEDGER_GRAVITY];
  contactStrain = slot[VBOX_LEDGER_CONTACT_STRAIN];
  bondStrain = slot[VBOX_LEDGER_BOND_STRAIN];
  slip += slot[VBOX_LEDGER_SLIP];
  damping += slot[VBOX_LEDGER_DAMPING];
  bondBreak += slot[VBOX_LEDGER_BOND_BREAK];
  wallWork += slot[VBOX_LEDGER_WALL_WORK];
  prescribedWork += slot[VBOX_LEDGER_PRESCRIBED];
  if (!started) {
    initial = mechanical();
    gravityStart = gravity;
    started = true;
  } else if (rebase) {
    commandWork += residual() - before;
  }
}

} // namespace vbox
