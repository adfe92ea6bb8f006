// Local (non-viscous) damping, PHYSICS.md §6: F_d = -alpha |F| sign(v), sign(0) = 0.
#ifndef VBOX_CONTACT_LOCALDAMPING_H
#define VBOX_CONTACT_LOCALDAMPING_H

#include <math.h>

namespace vbox {

/// Damping force of one degree of freedom; F is the total unbalanced force including
/// gravity, v the latest velocity v^{n-1/2} (§6).
inline double localDampingForce(double alpha, double force, double velocity) {
  double mag = alpha * fabs(force);
  return velocity > 0.0 ? -mag : (velocity < 0.0 ? mag : 0.0);
}

} // namespace vbox

#endif
