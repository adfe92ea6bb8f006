// Linear contact model (PHYSICS.md §4): series stiffnesses and the total-form normal force.
#ifndef VBOX_CONTACT_LINEARSPRING_H
#define VBOX_CONTACT_LINEARSPRING_H

namespace vbox {

/// Two springs in series, k = kA kB / (kA + kB) (§4); 0 when both are 0. The quotient is taken
/// either way and then selected, so a vectorised loop needs no branch.
inline double seriesStiffness(double kA, double kB) {
  double sum = kA + kB;
  double k = kA * kB / sum;
  return sum > 0.0 ? k : 0.0;
}

/// Normal force and shear stiffness of a contact at overlap U.
struct ContactStiffness {
  double fn; ///< N, compression positive
  double ks; ///< N/m, tangent shear stiffness for this step
};

/// Linear law: F_n = K_n U (total form), k_s constant (§4). U may be negative only for
/// contact-bonded pairs, which carry tension; the caller decides.
inline ContactStiffness linearSpring(double Kn, double ks, double U) { return {Kn * U, ks}; }

} // namespace vbox

#endif
