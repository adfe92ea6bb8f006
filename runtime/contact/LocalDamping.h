// Local (non-viscous) damping, PHYSICS.md §6: F_d = -alpha |F| sign(v), sign(0) = 0.
#ifndef VBOX_CONTACT_LOCALDAMPING_H
#define VBOX_CONTACT_LOCALDAMPING_H

#include <math.h>

namespace vbox {

/// Damping force of one degree of freedom; F is the total unbalanced force including
/// gravity, v the latest velocity v^{n-1/2} (§6).
inline double localDampingForce(double alpha, double force, double velocity) {
  double mag = alpha * fabs(force);
  // -sign(v) as an exact -1, 0 or +1 and a multiply, not nested branches: the sign of v
  // flips at random between particles. (Equal to the branches for any finite force.)
  double minusSign = static_cast<double>(velocity < 0.0) - static_cast<double>(velocity > 0.0);
  return mag * minusSign;
}

} // namespace vbox

#endif
