// Incremental shear spring with Coulomb slip (PHYSICS.md §4, §5.1) and its slip dissipation (§10).
#ifndef VBOX_CONTACT_SHEARSPRING_H
#define VBOX_CONTACT_SHEARSPRING_H

#include <math.h>

namespace vbox {

/// F_s <- F_s - k_s dU_s, without a slip limit (bonded contacts).
inline double shearIncrement(double fsOld, double ks, double dUs) { return fsOld - ks * dUs; }

/// Work the particles do on a shear spring over one step, by the trapezoid rule (§10):
/// -(F_s,old + F_s,new)/2 times the shear displacement dUs.
inline double shearWork(double fsOld, double fsNew, double dUs) { return -0.5 * (fsOld + fsNew) * dUs; }

/// Coulomb limit |F_s| <= mu F_n (§4): the trial force clipped to limit = mu F_n with its sign.
/// Where it clips, limit >= 0, so fsTrial != 0: its sign is a sign-bit copy, not a branch (a
/// sliding pack's shear forces change sign at random between contacts).
inline double coulombLimit(double fsTrial, double limit) {
  return fabs(fsTrial) <= limit ? fsTrial : copysign(limit, fsTrial);
}

/// Energy dissipated by the slip part of dUs when the force was clipped to fsNew (§10): the
/// shear work over the slip displacement dUs - dU_elastic.
inline double coulombSlipWork(double fsOld, double fsNew, double ks, double dUs) {
  double dUspring = (fsOld - fsNew) / ks; // taken either way, then selected (no branch)
  double dUelastic = ks > 0.0 ? dUspring : dUs;
  return shearWork(fsOld, fsNew, dUs - dUelastic);
}

/// coulombLimit with mu F_n; *slipWork receives coulombSlipWork where it clipped, else 0.
/// slipWork may be null where the caller books the shear work otherwise (Hertz-Mindlin: the
/// whole work, shearWork), saving a division.
inline double coulombSlip(double fsOld, double fsTrial, double ks, double dUs, double mu,
                          double fn, double *slipWork) {
  double limit = mu * fn;
  bool sticks = fabs(fsTrial) <= limit;
  double fsNew = coulombLimit(fsTrial, limit);
  if (slipWork)
    *slipWork = sticks ? 0.0 : coulombSlipWork(fsOld, fsNew, ks, dUs);
  return fsNew;
}

} // namespace vbox

#endif
