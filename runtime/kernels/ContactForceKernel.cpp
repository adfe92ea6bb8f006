// Phase 1 of a step: force-displacement of every ball-ball pair and ball-wall entry of a chunk
// of particles (PHYSICS.md §2.1 step 2, §3-§5, §7-§8), written into per-contact storage, and
// each particle's own-side sum (its row as body A, its walls) into fx/fy/moment.
//
// Compiled twice (TEAM.md): natively into libvboxrt as the reference path and by clang-19 to
// bitcode that the compiler specialises with a constant config. Kernel rules: no STL, no
// exceptions, no I/O, no OpenMP; only sqrt/fabs-level math.
#include "contact/ContactBond.h"
#include "contact/ElasticBond.h"
#include "contact/HertzMindlin.h"
#include "contact/LinearSpring.h"
#include "contact/ShearSpring.h"
#include "kernels/BranchFree.h"
#include "stability/ContactDepthLimits.h"
#include "vbox_kernel.h"

#include <math.h>

namespace {

using namespace vbox;

struct Material {
  double fric, kn, ks, shear, poiss;
  unsigned model;
};

inline Material materialOf(const KernelConfig *cfg, const KernelView *v, uint64_t i) {
  if (cfg->features & VBOX_FEAT_UNIFORM_MATERIAL)
    return {cfg->fric, cfg->kn, cfg->ks, cfg->shear, cfg->poiss, cfg->model};
  const uint32_t u = cfg->uniformFields;
  if (u == 0u)
    return {v->fric[i], v->kn[i], v->ks[i], v->shear[i], v->poiss[i], v->model[i]};
  // A partly uniform material (specialised kernels only): the shared fields are the config's
  // literals, so e.g. one SHEAR and POISS make the Hertz coefficients of every pair constant.
  return {u & VBOX_UNIFORM_FRIC ? cfg->fric : v->fric[i], u & VBOX_UNIFORM_KN ? cfg->kn : v->kn[i],
          u & VBOX_UNIFORM_KS ? cfg->ks : v->ks[i],
          u & VBOX_UNIFORM_SHEAR ? cfg->shear : v->shear[i],
          u & VBOX_UNIFORM_POISS ? cfg->poiss : v->poiss[i],
          u & VBOX_UNIFORM_MODEL ? cfg->model : (unsigned)v->model[i]};
}

// Per-call constants of a uniform material: the Hertz coefficients of a ball-ball contact
// (arithmetic mean of two equal materials, §5.2) and of a ball-wall contact (§5.3).
struct UniformHertz {
  HertzCoefficients ballBall, ballWall;
};

inline UniformHertz uniformHertz(const KernelConfig *cfg) {
  return {hertzCoefficients(0.5 * (cfg->shear + cfg->shear), 0.5 * (cfg->poiss + cfg->poiss)),
          hertzCoefficients(cfg->shear, cfg->poiss)};
}

inline bool useHertz(const KernelConfig *cfg, unsigned modelA, unsigned modelB) {
  if (!(cfg->features & VBOX_FEAT_HERTZ))
    return false;
  if (!(cfg->features & VBOX_FEAT_LINEAR))
    return true;
  return modelA == VBOX_MODEL_HERTZ && modelB == VBOX_MODEL_HERTZ;
}

// Shear displacement of a contact over the last step (§3.3-§3.4): the relative velocity
// along s minus the spins at their lever arms, times dt.
inline double pairShearStep(const KernelView *v, uint64_t i, uint32_t j, double sx, double sy,
                            double leverA, double leverB, double dt) {
  double dvx = v->vx[j] - v->vx[i], dvy = v->vy[j] - v->vy[i];
  return (dvx * sx + dvy * sy - (v->spin[i] * leverA + v->spin[j] * leverB)) * dt;
}

inline double wallShearStep(const KernelView *v, uint64_t p, const WallSegment *w, double sx,
                            double sy, double lever, double dt) {
  double dvx = v->vx[p] - w->vx, dvy = v->vy[p] - w->vy;
  return (dvx * sx + dvy * sy - v->spin[p] * lever) * dt;
}

// Energy a shear spring loses when its contact opens with F_s != 0 (§10): the work of the
// last step's half-kick (the spring force falls from F_s to 0), and for a linear spring its
// strain 1/2 F_s^2/k_s, which the state form booked; a Hertz spring has only its work.
inline double releasedShearEnergy(const KernelConfig *cfg, const Material &a, const Material &b,
                                  double fs, double ks, double dUs) {
  double work = shearWork(fs, 0.0, dUs);
  return useHertz(cfg, a.model, b.model) || !(ks > 0.0) ? work : work + 0.5 * fs * fs / ks;
}

// This chunk's ledger sums, kept in registers and written once at the end.
struct Sums {
  double contactStrain = 0.0, bondStrain = 0.0, slip = 0.0, bondBreak = 0.0, wallWork = 0.0;
  double bondsBroken = 0.0;
};

inline double smaller(double a, double b) { return a < b ? a : b; }

// The overlap guard: a contact deeper than half the smaller radius that also closed by more
// than a twentieth of that radius in the last step (dU = -v_n dt). Depth alone is no sign of
// instability: a slowly loaded Hertz pile (the manual's bonded push, 100-200 MPa on
// G = 2.9 GPa spheres) reaches U = R/2 quasi-statically, closing by 1e-4 R per step, while a
// diverging contact or an impact too fast to resolve closes by a sizeable part of R per step.
inline bool runawayOverlap(double overlap, double closing, double rMin) {
  return overlap > kDeepOverlapRatio * rMin && closing > kFastClosingRatio * rMin;
}

// The lowest particle index wins (pairs before walls for the same particle): the report
// names the same particle whatever order the kernel visits the contacts in.
inline void flagStatus(KernelView *v, uint64_t chunk, int64_t code, uint64_t particle) {
  int64_t *s = v->chunkStatus + 2 * chunk;
  if (s[0] == VBOX_GUARD_OK || (s[0] == code && (int64_t)particle < s[1])) {
    s[0] = code;
    s[1] = (int64_t)particle;
  }
}

// What pair k adds to its row's particle (body A): the opposite of the force on j, and its
// moment on A. The caller sums these along the row; only B's side is stored.
struct OwnSide {
  double fx, fy, m;
};

// The geometry and kinematics of kPairBlock consecutive pairs, computed ahead of their force
// law in a loop without branches that the compilers vectorise: the square roots and the
// division of the touching pairs no longer wait behind the previous pair's branches. The
// not-touching pairs compute them too and ignore them.
constexpr uint32_t kPairBlock = 16;

struct PairGeometry {
  double d2[kPairBlock], nx[kPairBlock], ny[kPairBlock], U[kPairBlock];
  double dU[kPairBlock], dUs[kPairBlock]; // closing and shear displacement over the step
  double hertzScale[kPairBlock]; // sqrt(2 R~ U), with Hertz contacts only; NaN where U < 0
};

// Pairs k0 .. k0 + kPairBlock - 1; past kEnd the block repeats pair kEnd - 1, so the loop has a
// fixed trip count (those slots are never read).
inline void pairGeometry(const KernelConfig *cfg, const KernelView *v, uint32_t k0,
                         uint32_t kEnd, PairGeometry &g) {
  for (uint32_t t = 0; t < kPairBlock; ++t) {
    uint32_t k = k0 + t < kEnd ? k0 + t : kEnd - 1;
    uint32_t i = v->pairI[k], j = v->pairJ[k];
    double rA = v->radius[i], rB = v->radius[j];
    double dx = v->x[j] - v->x[i], dy = v->y[j] - v->y[i];
    double d2 = dx * dx + dy * dy;
    double d = sqrt(d2), rSum = rA + rB;
    // One division gives both 1/d and 1/(RA + RB) (for the Hertz radius R~).
    double inv = 1.0 / (d * rSum);
    double invD = rSum * inv;
    double nx = dx * invD, ny = dy * invD;
    double U = rSum - d;
    double vn = (v->vx[j] - v->vx[i]) * nx + (v->vy[j] - v->vy[i]) * ny;
    g.d2[t] = d2;
    g.nx[t] = nx;
    g.ny[t] = ny;
    g.U[t] = U;
    g.dU[t] = -vn * cfg->dt;
    g.dUs[t] = pairShearStep(v, i, j, -ny, nx, rA - 0.5 * U, rB - 0.5 * U, cfg->dt);
    if (cfg->features & VBOX_FEAT_HERTZ)
      g.hertzScale[t] = hertzScale(hertzRadiusBallBall(rA, rB, d * inv), U);
  }
}

// Ball-ball pair k of row i (A = i, B = j; n from A to B, s = (-n_y, n_x), §3.1, §3.3-§3.4),
// slot t of its geometry block.
inline OwnSide pairForce(const KernelConfig *cfg, KernelView *v, const UniformHertz &uh,
                         uint64_t chunk, uint64_t i, uint32_t k, const PairGeometry &g,
                         uint32_t t, Sums &sums) {
  uint32_t j = v->pairJ[k];
  double rA = v->radius[i], rB = v->radius[j];
  vbox_bond *bond = 0;
  if (cfg->features & (VBOX_FEAT_CONTACT_BONDS | VBOX_FEAT_ELASTIC_BONDS)) {
    int32_t b = v->pairBond[k];
    if (b >= 0 && !v->bonds[b].broken)
      bond = v->bonds + b;
  }
  double rSum = rA + rB;
  if (!bond && g.d2[t] >= rSum * rSum) {
    if ((cfg->features & VBOX_FEAT_LEDGER) && v->pairFs[k] != 0.0) {
      // Opened within the step: d exceeds R_A + R_B by at most the step's separation, so the
      // contact frame at d = R_A + R_B (levers R_A, R_B) serves without a square root.
      double dx = v->x[j] - v->x[i], dy = v->y[j] - v->y[i];
      double inv = 1.0 / rSum;
      double dUs = pairShearStep(v, i, j, -dy * inv, dx * inv, rA, rB, cfg->dt);
      Material mA = materialOf(cfg, v, i), mB = materialOf(cfg, v, j);
      sums.slip += releasedShearEnergy(cfg, mA, mB, v->pairFs[k], seriesStiffness(mA.ks, mB.ks),
                                       dUs);
    }
    v->pairFs[k] = 0.0;
    v->pairFx[k] = 0.0;
    v->pairFy[k] = 0.0;
    v->pairMb[k] = 0.0;
    return {0.0, 0.0, 0.0};
  }
  double nx = g.nx[t], ny = g.ny[t];
  double sx = -ny, sy = nx;
  double U = g.U[t];
  double leverA = rA - 0.5 * U, leverB = rB - 0.5 * U;
  double dt = cfg->dt;
  double dU = g.dU[t], dUs = g.dUs[t];

  if (runawayOverlap(U, dU, smaller(rA, rB)))
    flagStatus(v, chunk, VBOX_GUARD_OVERLAP, i);

  Material mA = materialOf(cfg, v, i), mB = materialOf(cfg, v, j);
  double mu = smaller(mA.fric, mB.fric);
  bool contactBonded = bond && bond->kind == VBOX_BOND_CONTACT;
  double fn = 0.0, fs = 0.0, ks = 0.0, strain = 0.0, slip = 0.0;
  if (U > 0.0 || contactBonded) {
    ContactStiffness c;
    bool hertz = useHertz(cfg, mA.model, mB.model);
    if (hertz) {
      HertzCoefficients h = (cfg->features & VBOX_FEAT_UNIFORM_MATERIAL)
                                ? uh.ballBall
                                : hertzCoefficients(0.5 * (mA.shear + mB.shear),
                                                    0.5 * (mA.poiss + mB.poiss));
      c = hertzMindlinScaled(h, g.hertzScale[t], U);
    } else {
      c = linearSpring(seriesStiffness(mA.kn, mB.kn), seriesStiffness(mA.ks, mB.ks), U);
    }
    fn = c.fn;
    ks = c.ks;
    double fsTrial = shearIncrement(v->pairFs[k], ks, dUs);
    if (contactBonded) {
      ContactBondResult r = contactBond(fn, fsTrial, bond->fnc, bond->fsc, mu);
      fn = r.fn;
      fs = r.fs;
      if (r.broken) {
        bond->broken = 1u;
        sums.bondsBroken += 1.0;
        if (cfg->features & VBOX_FEAT_LEDGER) {
          double kn = seriesStiffness(mA.kn, mB.kn);
          double before = (kn > 0.0 ? 0.5 * c.fn * c.fn / kn : 0.0) +
                          (ks > 0.0 ? 0.5 * fsTrial * fsTrial / ks : 0.0);
          double after = (kn > 0.0 ? 0.5 * fn * fn / kn : 0.0) +
                         (ks > 0.0 ? 0.5 * fs * fs / ks : 0.0);
          sums.bondBreak += before - after;
        }
      }
    } else {
      fs = coulombSlip(v->pairFs[k], fsTrial, ks, dUs, mu, fn, hertz ? nullptr : &slip);
    }
    if (cfg->features & VBOX_FEAT_LEDGER) {
      if (hertz) {
        // Mindlin's k_s follows F_n^(1/3), so its shear spring has no strain energy to book:
        // its work goes to slip (docs/physics.md, energy ledger).
        strain = 0.4 * fn * U;
        slip = shearWork(v->pairFs[k], fs, dUs);
      } else {
        double kn = seriesStiffness(mA.kn, mB.kn);
        strain = kn > 0.0 ? 0.5 * fn * fn / kn : 0.0;
        if (ks > 0.0)
          strain += 0.5 * fs * fs / ks;
      }
    }
  } else if ((cfg->features & VBOX_FEAT_LEDGER) && v->pairFs[k] != 0.0) {
    // An elastic-bonded pair whose contact opened.
    slip = releasedShearEnergy(cfg, mA, mB, v->pairFs[k], seriesStiffness(mA.ks, mB.ks), dUs);
  }
  v->pairFs[k] = fs;

  double bondMoment = 0.0;
  if ((cfg->features & VBOX_FEAT_ELASTIC_BONDS) && bond && bond->kind == VBOX_BOND_ELASTIC) {
    double dTheta = (v->spin[j] - v->spin[i]) * dt;
    // The forces before the step, whose strain a break releases: the strain is taken only
    // then (the copy's unused fields fold away).
    const vbox_bond before = *bond;
    if (elasticBondStep(bond, dU, dUs, dTheta)) {
      sums.bondsBroken += 1.0;
      sums.bondBreak += (cfg->features & VBOX_FEAT_LEDGER) ? elasticBondStrain(&before) : 0.0;
    } else {
      fn += bond->fn;
      fs += bond->fs;
      bondMoment = bond->m;
      if (cfg->features & VBOX_FEAT_LEDGER)
        sums.bondStrain += elasticBondStrain(bond);
    }
  }
  sums.contactStrain += strain;
  sums.slip += slip;

  double fx = fn * nx + fs * sx, fy = fn * ny + fs * sy;
  v->pairFx[k] = fx;
  v->pairFy[k] = fy;
  v->pairMb[k] = -leverB * fs + bondMoment;
  return {fx, fy, -leverA * fs - bondMoment};
}

// Ball-wall entry e of particle p (wall = body A, ball = body B, §3.2).
inline void wallForce(const KernelConfig *cfg, KernelView *v, const UniformHertz &uh,
                      uint64_t chunk, uint64_t p, uint32_t e, Sums &sums) {
  const WallSegment *w = v->walls + v->wallIndex[e];
  double bx = v->x[p], by = v->y[p], r = v->radius[p];
  double relx = bx - w->x1, rely = by - w->y1;
  double nwx = -w->ey, nwy = w->ex;
  double tau = relx * w->ex + rely * w->ey;
  double h = relx * nwx + rely * nwy;
  double nx = nwx, ny = nwy, dist = h;
  bool touching = h > 0.0;
  if (touching && (tau < 0.0 || tau >= w->len)) { // face is [0, len): a joint pushes once
    bool atP1 = tau < 0.0;
    double qx = atP1 ? w->x1 : w->x2, qy = atP1 ? w->y1 : w->y2;
    int32_t partner = atP1 ? w->partner1 : w->partner2;
    if (partner >= 0) {
      // A shared node: the partner's face takes the ball if it covers it, else the lower
      // index takes the end contact, so the joint pushes once (no tunnelling, no doubling).
      const WallSegment *o = v->walls + partner;
      double ox = bx - o->x1, oy = by - o->y1;
      double oTau = ox * o->ex + oy * o->ey;
      double oH = -ox * o->ey + oy * o->ex;
      if (oH > 0.0 && (oTau >= 0.0 && oTau <= o->len))
        touching = false;
      else if (oH > 0.0 && (uint32_t)partner < v->wallIndex[e])
        touching = false;
    }
    double ex = bx - qx, ey = by - qy;
    dist = sqrt(ex * ex + ey * ey);
    if (dist > 0.0) {
      nx = ex / dist;
      ny = ey / dist;
    }
  }
  double delta = r - dist;
  if (!touching || delta <= 0.0) {
    if ((cfg->features & VBOX_FEAT_LEDGER) && v->wallFs[e] != 0.0) {
      double dUs = wallShearStep(v, p, w, -ny, nx, r - 0.5 * delta, cfg->dt);
      Material m = materialOf(cfg, v, p);
      sums.slip += releasedShearEnergy(cfg, m, m, v->wallFs[e], seriesStiffness(m.ks, w->ks), dUs);
    }
    v->wallFs[e] = 0.0;
    v->wallFx[e] = 0.0;
    v->wallFy[e] = 0.0;
    v->wallM[e] = 0.0;
    return;
  }
  double sx = -ny, sy = nx;
  double lever = r - 0.5 * delta;
  double vn = (v->vx[p] - w->vx) * nx + (v->vy[p] - w->vy) * ny;
  double dUs = wallShearStep(v, p, w, sx, sy, lever, cfg->dt);
  if (runawayOverlap(delta, -vn * cfg->dt, r))
    flagStatus(v, chunk, VBOX_GUARD_OVERLAP, p);

  Material m = materialOf(cfg, v, p);
  double mu = smaller(m.fric, w->fric);
  ContactStiffness c;
  double strain;
  bool hertz = useHertz(cfg, m.model, m.model);
  if (hertz) {
    double rTilde, uEff;
    hertzWallGeometry(cfg->hertzWallMode, r, delta, &rTilde, &uEff);
    HertzCoefficients h = (cfg->features & VBOX_FEAT_UNIFORM_MATERIAL)
                              ? uh.ballWall
                              : hertzCoefficients(m.shear, m.poiss);
    c = hertzMindlin(h, rTilde, uEff);
    strain = 0.4 * c.fn * uEff;
  } else {
    double kn = seriesStiffness(m.kn, w->kn);
    c = linearSpring(kn, seriesStiffness(m.ks, w->ks), delta);
    strain = kn > 0.0 ? 0.5 * c.fn * c.fn / kn : 0.0;
  }
  double slip = 0.0, fsOld = v->wallFs[e];
  double fs = coulombSlip(fsOld, shearIncrement(fsOld, c.ks, dUs), c.ks, dUs, mu, c.fn,
                          hertz ? nullptr : &slip);
  v->wallFs[e] = fs;
  double fx = c.fn * nx + fs * sx, fy = c.fn * ny + fs * sy;
  v->wallFx[e] = fx;
  v->wallFy[e] = fy;
  v->wallM[e] = -lever * fs;
  if (cfg->features & VBOX_FEAT_LEDGER) {
    if (hertz) // as for ball-ball contacts
      slip = shearWork(fsOld, fs, dUs);
    else if (c.ks > 0.0)
      strain += 0.5 * fs * fs / c.ks;
    sums.contactStrain += strain;
    sums.slip += slip;
    sums.wallWork += (fx * w->vx + fy * w->vy) * cfg->dt;
  }
}

} // namespace

// Local copies of the config and the view: stores through the arrays cannot alias them, so
// constants and array bases stay in registers across the loop.
extern "C" void vbox_kernel_contact_forces(const vbox_kernel_config *config,
                                           vbox_kernel_view *view, uint64_t begin,
                                           uint64_t end) {
  const KernelConfig local = *config;
  KernelView localView = *view;
  const KernelConfig *cfg = &local;
  KernelView *v = &localView;
  uint64_t chunk = begin / cfg->chunkSize;
  double *ledger = v->chunkLedger + chunk * VBOX_LEDGER_SLOTS;
  const UniformHertz uh = uniformHertz(cfg);
  Sums sums;
  // Each particle's own side, in a fixed order: its row as body A, then its walls; the
  // integrate kernel adds the incoming pairs (body B) after it. Rows without pairs keep the
  // 0 written first.
  for (uint64_t i = begin; i < end; ++i) {
    v->fx[i] = 0.0;
    v->fy[i] = 0.0;
    v->moment[i] = 0.0;
  }
  // Every pair of the chunk in one flat loop (pair k belongs to row pairI[k]): a loop per
  // row of 1-6 pairs would end at unpredictable places. The row sums ride along as one
  // segmented sum, restarted from 0 after each row's last pair without a branch.
  double fx = 0.0, fy = 0.0, m = 0.0;
  PairGeometry g;
  const uint32_t kEnd = v->pairOffset[end];
  for (uint32_t k0 = v->pairOffset[begin]; k0 < kEnd; k0 += kPairBlock) {
    pairGeometry(cfg, v, k0, kEnd, g);
    const uint32_t tEnd = kEnd - k0 < kPairBlock ? kEnd - k0 : kPairBlock;
    for (uint32_t t = 0; t < tEnd; ++t) {
      uint32_t k = k0 + t, i = v->pairI[k];
      OwnSide own = pairForce(cfg, v, uh, chunk, i, k, g, t, sums);
      fx -= own.fx;
      fy -= own.fy;
      m += own.m;
      v->fx[i] = fx;
      v->fy[i] = fy;
      v->moment[i] = m;
      bool rowGoesOn = k + 1 != v->pairOffset[i + 1];
      fx = selectBits(rowGoesOn, fx, 0.0);
      fy = selectBits(rowGoesOn, fy, 0.0);
      m = selectBits(rowGoesOn, m, 0.0);
    }
  }
  if (cfg->features & VBOX_FEAT_WALLS)
    for (uint64_t i = begin; i < end; ++i)
      for (uint32_t e = v->wallOffset[i], eEnd = v->wallOffset[i + 1]; e < eEnd; ++e) {
        wallForce(cfg, v, uh, chunk, i, e, sums);
        v->fx[i] += v->wallFx[e];
        v->fy[i] += v->wallFy[e];
        v->moment[i] += v->wallM[e];
      }
  ledger[VBOX_LEDGER_CONTACT_STRAIN] += sums.contactStrain;
  ledger[VBOX_LEDGER_BOND_STRAIN] += sums.bondStrain;
  ledger[VBOX_LEDGER_SLIP] += sums.slip;
  ledger[VBOX_LEDGER_BOND_BREAK] += sums.bondBreak;
  ledger[VBOX_LEDGER_WALL_WORK] += sums.wallWork;
  ledger[VBOX_LEDGER_BONDS_BROKEN] += sums.bondsBroken;
}
