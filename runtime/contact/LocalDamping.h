// Local (non-viscous) damping, PHYSICS.md §6: F_d = -alpha |F| sign(v), sign(0) = 0.
#ifndef VBOX_CONTACT_LOCALDAMPING_H
#define VBOX_CONTACT_LOCALDAMPING_H

#include <math.h>

namespace vbox {

/// Damping force of one degree of freedom; F is the total unbalanced force including
/// gravity, v the latest velocity v^{n-1/2} (§6).
inline double localDampingForce(double alpha, double force, double velocity) {
  double mag = alpha * fabs(force);
  // mag * -sign(v) without a branch (the sign of v flips at random between particles) and
  // without building -sign(v) as a number: mag (>= +0, alpha is in [0, 1)) with the sign of
  // -v, or +0 where v is 0. The same value as the product for any finite force.
  return ((velocity < 0.0) | (velocity > 0.0)) ? copysign(mag, -velocity) : 0.0;
}

} // namespace vbox

#endif
