// Incremental shear spring with Coulomb slip (PHYSICS.md §4, §5.1) and its slip dissipation (§10).
#ifndef VBOX_CONTACT_SHEARSPRING_H
#define VBOX_CONTACT_SHEARSPRING_H

#include <math.h>

namespace vbox {

/// F_s <- F_s - k_s dU_s, without a slip limit (bonded contacts).
inline double shearIncrement(double fsOld, double ks, double dUs) { return fsOld - ks * dUs; }

/// The compliance 1/k_s of a shear spring (0 for k_s = 0, which stores no energy): the slip
/// work and the ledger's strain energy F_s^2/(2 k_s) multiply by it. One division, taken as
/// soon as k_s is known, off the chain that ends in F_s.
inline double shearCompliance(double ks) { return ks > 0.0 ? 1.0 / ks : 0.0; }

/// Coulomb limit |F_s| <= mu F_n (§4): the trial force is clipped to mu F_n sign(F_s).
/// *slipWork receives the energy dissipated by the slip part of dUs (§10):
/// -(F_s,old + F_s,new)/2 times the slip displacement dUs - dU_elastic, where
/// dU_elastic = (F_s,old - F_s,new) / k_s (`compliance` = shearCompliance(k_s)).
inline double coulombSlip(double fsOld, double fsTrial, double compliance, double dUs,
                          double mu, double fn, double *slipWork) {
  double limit = mu * fn;
  if (fabs(fsTrial) <= limit) {
    *slipWork = 0.0;
    return fsTrial;
  }
  // limit >= 0 here, so fsTrial != 0: its sign is a sign-bit copy, not a branch (a sliding
  // pack's shear forces change sign at random between contacts).
  double fsNew = copysign(limit, fsTrial);
  double dUelastic = compliance > 0.0 ? (fsOld - fsNew) * compliance : dUs;
  *slipWork = -0.5 * (fsOld + fsNew) * (dUs - dUelastic);
  return fsNew;
}

} // namespace vbox

#endif
