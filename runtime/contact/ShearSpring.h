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

/// Coulomb limit |F_s| <= mu F_n (§4): the trial force is clipped to mu F_n sign(F_s).
/// *slipWork receives the energy dissipated by the slip part of dUs (§10): the shear work
/// over the slip displacement dUs - dU_elastic. slipWork may be null where the caller books
/// the shear work otherwise (Hertz-Mindlin: the whole work, shearWork), saving a division.
inline double coulombSlip(double fsOld, double fsTrial, double ks, double dUs, double mu,
                          double fn, double *slipWork) {
  double limit = mu * fn;
  if (fabs(fsTrial) <= limit) {
    if (slipWork)
      *slipWork = 0.0;
    return fsTrial;
  }
  // limit >= 0 here, so fsTrial != 0: its sign is a sign-bit copy, not a branch (a sliding
  // pack's shear forces change sign at random between contacts).
  double fsNew = copysign(limit, fsTrial);
  if (slipWork) {
    double dUelastic = ks > 0.0 ? (fsOld - fsNew) / ks : dUs;
    *slipWork = shearWork(fsOld, fsNew, dUs - dUelastic);
  }
  return fsNew;
}

} // namespace vbox

#endif
