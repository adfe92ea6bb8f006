// Simplified Hertz-Mindlin, PFC 4.0 form (PHYSICS.md §5.1-§5.3), with one square root.
#ifndef VBOX_CONTACT_HERTZMINDLIN_H
#define VBOX_CONTACT_HERTZMINDLIN_H

#include "contact/LinearSpring.h"
#include <math.h>

namespace vbox {

/// F_n = h_n U^{3/2} with h_n = 2G sqrt(2R~) / (3(1-nu)), and
/// k_s = 2 (3 G^2 (1-nu) R~)^{1/3} / (2-nu) F_n^{1/3} (§5.1). Both follow from
/// s = sqrt(2 R~ U): F_n = 2G/(3(1-nu)) s U and k_s = 2G/(2-nu) s, so no pow or cbrt.
/// U must be > 0 (Hertz contacts never carry tension).
struct HertzCoefficients {
  double normal; ///< 2G / (3(1-nu)), Pa: F_n = normal s U
  double shear;  ///< 2G / (2-nu), Pa: k_s = shear s
};

/// The material part of the law: two divisions that a kernel with one material does once
/// per call instead of once per contact (same operations, so the same bits).
inline HertzCoefficients hertzCoefficients(double G, double nu) {
  return {2.0 * G / (3.0 * (1.0 - nu)), 2.0 * G / (2.0 - nu)};
}

inline ContactStiffness hertzMindlin(const HertzCoefficients &h, double rTilde, double U) {
  double s = sqrt(2.0 * rTilde * U);
  return {h.normal * s * U, h.shear * s};
}

inline ContactStiffness hertzMindlin(double G, double nu, double rTilde, double U) {
  return hertzMindlin(hertzCoefficients(G, nu), rTilde, U);
}

/// Ball-ball combination, PFC 4.0 (§5.2): R~ = 2 RA RB / (RA + RB), arithmetic G and nu.
/// The caller passes 1/(RA + RB), which the kernel gets from a division it shares.
inline double hertzRadiusBallBall(double rA, double rB, double invRadiusSum) {
  return 2.0 * rA * rB * invRadiusSum;
}

/// Ball-wall (§5.3): the wall's kn/ks are ignored and the ball's G, nu are used. Option A
/// (default): R~ = R, U = delta. Option B (mirror ball, rigid flat): R~ = R, U = 2 delta.
/// Option C (PFC 5): R~ = 2R, U = delta. Returns the effective R~ and U through the pointers.
inline void hertzWallGeometry(unsigned mode, double radius, double delta, double *rTilde,
                              double *uEff) {
  *rTilde = mode == 2u ? 2.0 * radius : radius;
  *uEff = mode == 1u ? 2.0 * delta : delta;
}

} // namespace vbox

#endif
