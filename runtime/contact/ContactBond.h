// PFC contact bond (PHYSICS.md §7.3-§7.4): tension allowed, no slip, breaks at n_bond/s_bond forces.
#ifndef VBOX_CONTACT_CONTACTBOND_H
#define VBOX_CONTACT_CONTACTBOND_H

#include <math.h>

namespace vbox {

/// Outcome of one step of a contact bond; fn, fs are the forces the contact carries.
struct ContactBondResult {
  double fn;
  double fs;
  bool broken;
};

/// fn = K_n U (may be tensile), fs the shear force after its increment without slip.
/// Order (§7.3): tension -fn >= fnc breaks and zeroes both forces; else |fs| >= fsc breaks
/// and the forces are kept this step only if fn > 0 and |fs| <= mu fn, otherwise the
/// unbonded rules apply at once (no tension, shear clipped to mu fn).
inline ContactBondResult contactBond(double fn, double fs, double fnc, double fsc, double mu) {
  if (-fn >= fnc)
    return {0.0, 0.0, true};
  if (fabs(fs) < fsc)
    return {fn, fs, false};
  if (fn > 0.0 && fabs(fs) <= mu * fn)
    return {fn, fs, true};
  double fnFree = fn > 0.0 ? fn : 0.0;
  double limit = mu * fnFree;
  double fsFree = fabs(fs) <= limit ? fs : (fs > 0.0 ? limit : -limit);
  return {fnFree, fsFree, true};
}

} // namespace vbox

#endif
