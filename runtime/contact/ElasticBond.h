// Elastic (parallel-type) bond, PHYSICS.md §8: cross-section, springs, incremental forces, breakage.
#ifndef VBOX_CONTACT_ELASTICBOND_H
#define VBOX_CONTACT_ELASTICBOND_H

#include "vbox_kernel.h"
#include <math.h>

namespace vbox {

/// Bond cross-section (§8.1): slab of thickness 1 (A = 2 Rb, I = 2/3 Rb^3) or circle
/// (A = pi Rb^2, I = pi/4 Rb^4).
inline void elasticBondSection(bool slab, double rbar, double *area, double *inertia) {
  const double pi = 3.14159265358979323846;
  if (slab) {
    *area = 2.0 * rbar;
    *inertia = 2.0 * rbar * rbar * rbar / 3.0;
  } else {
    *area = pi * rbar * rbar;
    *inertia = 0.25 * pi * rbar * rbar * rbar * rbar;
  }
}

/// The compliances 1/knA, 1/ksA, 1/knI of bond parameters b (0 for a zero spring), kept for the
/// strain energy so that the step needs no division.
inline void elasticBondCompliances(vbox_bond_params *b) {
  b->cn = b->knA > 0.0 ? 1.0 / b->knA : 0.0;
  b->cs = b->ksA > 0.0 ? 1.0 / b->ksA : 0.0;
  b->cb = b->knI > 0.0 ? 1.0 / b->knI : 0.0;
}

/// Fill the springs of bond parameters b (section in the bond's cold record c) between radii rA,
/// rB (§8.2):
/// kn = Eb/(RA+RB), ks = Gb/(RA+RB), normal kn A, shear ks A, bending kn I; rbar = min(RA, RB)
/// (lambda = 1).
inline void elasticBondSprings(vbox_bond_params *b, vbox_bond_cold *c, bool slab, double rA,
                               double rB, double eb, double gb) {
  c->rbar = rA < rB ? rA : rB;
  elasticBondSection(slab, c->rbar, &c->area, &c->inertia);
  double knBar = eb / (rA + rB);
  double ksBar = gb / (rA + rB);
  b->knA = knBar * c->area;
  b->ksA = ksBar * c->area;
  b->knI = knBar * c->inertia;
  elasticBondCompliances(b);
}

/// Strengths sigma_c, tau_c (Pa) of a bond (kept in its cold record c), also kept as forces
/// over its section in its parameters b so that the breakage test needs no division:
/// sigma_max >= sigma_c  <=>  -Fn + |M| A Rb / I >= sigma_c A.
inline void elasticBondStrengths(vbox_bond_params *b, vbox_bond_cold *c, double sigc,
                                 double tauc) {
  c->sigc = sigc;
  c->tauc = tauc;
  b->fnLimit = sigc * c->area;
  b->fsLimit = tauc * c->area;
  b->bendArm = c->area * c->rbar / c->inertia;
}

/// Strain energy 1/2 [Fn^2/(kn A) + Fs^2/(ks A) + M^2/(kn I)] (§10), with the compliances
/// stored at creation in its parameters p (no division per step).
inline double elasticBondStrain(const vbox_bond *b, const vbox_bond_params *p) {
  return 0.5 * (b->fn * b->fn * p->cn + b->fs * b->fs * p->cs + b->m * b->m * p->cb);
}

/// Bond b's forces after one step of its springs p (§8.3): Fn += kn A dU, Fs -= ks A dUs,
/// M -= kn I dTheta, not yet tested for breakage.
inline vbox_bond elasticBondAdvanced(const vbox_bond *b, const vbox_bond_params *p, double dU,
                                     double dUs, double dTheta) {
  vbox_bond a = *b;
  a.fn += p->knA * dU;
  a.fs -= p->ksA * dUs;
  a.m -= p->knI * dTheta;
  return a;
}

/// Whether advanced forces a break their bond (§8.4): sigma_max = -Fn/A + |M| Rb / I >=
/// sigma_c or tau_max = |Fs|/A >= tau_c (>= so zero strengths break at the first load), both
/// multiplied by A (elasticBondStrengths). The test that the bond carries load decides only
/// for a zero strength (an unloaded bond never reaches a positive limit). Every compare is
/// made (&, |), so a loop over bonds needs no branch.
inline bool elasticBondBreaks(const vbox_bond *a, const vbox_bond_params *p) {
  bool overLimit = (-a->fn + fabs(a->m) * p->bendArm >= p->fnLimit) | (fabs(a->fs) >= p->fsLimit);
  bool loaded = (a->fn != 0.0) | (a->fs != 0.0) | (a->m != 0.0);
  return overLimit & loaded;
}

/// One step of bond b with parameters p (§8.3-§8.4): elasticBondAdvanced, then break where
/// elasticBondBreaks. Returns true when the bond broke this step; its forces are then zero.
inline bool elasticBondStep(vbox_bond *b, const vbox_bond_params *p, double dU, double dUs,
                            double dTheta) {
  vbox_bond a = elasticBondAdvanced(b, p, dU, dUs, dTheta);
  if (elasticBondBreaks(&a, p)) {
    b->fn = 0.0;
    b->fs = 0.0;
    b->m = 0.0;
    b->broken = 1u;
    return true;
  }
  *b = a;
  return false;
}

} // namespace vbox

#endif
