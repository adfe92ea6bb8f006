// The energy ledger (ARCHITECTURE.md §5, PHYSICS.md §10): state energies, accumulated work and
// dissipation, and the relative residual that is the run's error estimate.
#ifndef VBOX_INTEGRATE_ENERGYLEDGER_H
#define VBOX_INTEGRATE_ENERGYLEDGER_H

#include <cstdint>

namespace vbox {

struct EnergyLedger {
  // State at the last step, J.
  double kinetic = 0.0, gravity = 0.0, contactStrain = 0.0, bondStrain = 0.0;
  // Accumulated since the ledger started, J. slip: what the shear springs took and did not
  // give back (Coulomb slip, a spring's loss when its contact opens; for Hertz-Mindlin their
  // whole work, docs/physics.md "Shear springs").
  double slip = 0.0, damping = 0.0, bondBreak = 0.0;
  double wallWork = 0.0, prescribedWork = 0.0;
  /// Energy changed by commands between cycles (INI, PROP, BOND, DEL ...), J.
  double commandWork = 0.0;
  /// Total mechanical energy when the ledger started.
  double initial = 0.0;
  /// Gravitational energy when the ledger started (its change enters the scale).
  double gravityStart = 0.0;
  bool started = false;

  double mechanical() const { return kinetic + gravity + contactStrain + bondStrain; }
  double dissipated() const { return slip + damping + bondBreak; }
  double input() const { return wallWork + prescribedWork + commandWork; }
  /// mechanical + dissipated - (initial + input); 0 for exact bookkeeping.
  double residual() const { return mechanical() + dissipated() - initial - input(); }
  /// Scale of the energies involved, for the relative residual (potential energy counts
  /// only through its change, its zero being arbitrary).
  double scale() const;
  double relativeResidual() const;

  /// Fold in one step's per-chunk slots (VBOX_LEDGER_*). With `rebase` the residual jump
  /// of this step is booked as command work (state edited between cycles).
  void addStep(const double *chunkSlots, uint64_t nChunks, bool rebase);
};

} // namespace vbox

#endif
