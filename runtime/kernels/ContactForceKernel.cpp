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

inline Material uniformMaterial(const KernelConfig *cfg) {
  return {cfg->fric, cfg->kn, cfg->ks, cfg->shear, cfg->poiss, cfg->model};
}

inline Material materialOf(const KernelConfig *cfg, const KernelView *v, uint64_t i) {
  if (cfg->features & VBOX_FEAT_UNIFORM_MATERIAL)
    return uniformMaterial(cfg);
  // A partly uniform material (specialised kernels only): the shared fields are the config's
  // literals, so e.g. one SHEAR and POISS make the Hertz coefficients of every pair constant.
  // The particle's fields are loaded either way and selected bit by bit: a load in the arm of
  // a select is a branch to g++, which keeps the pair block from vectorising (the loads of
  // bound fields fold away in a specialised kernel). The model stays a conditional byte load:
  // the pair block takes it from its own pass, so it is not in the block's loop.
  const uint32_t u = cfg->uniformFields;
  Material own = {v->fric[i], v->kn[i], v->ks[i], v->shear[i], v->poiss[i], 0u};
  return {selectBits(u & VBOX_UNIFORM_FRIC, cfg->fric, own.fric),
          selectBits(u & VBOX_UNIFORM_KN, cfg->kn, own.kn),
          selectBits(u & VBOX_UNIFORM_KS, cfg->ks, own.ks),
          selectBits(u & VBOX_UNIFORM_SHEAR, cfg->shear, own.shear),
          selectBits(u & VBOX_UNIFORM_POISS, cfg->poiss, own.poiss),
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

// What a pair's law reads of one of its particles: read from the view where the law uses it
// (ViewBody: the loads stay where they were written, which the block's schedule follows), or
// loaded before (LoadedBody: a slice's rows, loaded once for all of its columns).
struct ViewBody {
  const KernelView *v;
  uint64_t i;
  double x() const { return v->x[i]; }
  double y() const { return v->y[i]; }
  double vx() const { return v->vx[i]; }
  double vy() const { return v->vy[i]; }
  double spin() const { return v->spin[i]; }
  double r() const { return v->radius[i]; }
};

struct LoadedBody {
  double px, py, pvx, pvy, pspin, pr;
  double x() const { return px; }
  double y() const { return py; }
  double vx() const { return pvx; }
  double vy() const { return pvy; }
  double spin() const { return pspin; }
  double r() const { return pr; }
};

// Shear displacement of a contact over the last step (§3.3-§3.4): the relative velocity
// along s minus the spins at their lever arms, times dt.
template <class BodyA, class BodyB>
inline double pairShearStep(const BodyA &a, const BodyB &b, double sx, double sy, double leverA,
                            double leverB, double dt) {
  double dvx = b.vx() - a.vx(), dvy = b.vy() - a.vy();
  return (dvx * sx + dvy * sy - (a.spin() * leverA + b.spin() * leverB)) * dt;
}

inline double wallShearStep(const KernelView *v, uint64_t p, const WallSegment *w, double sx,
                            double sy, double lever, double dt) {
  double dvx = v->vx[p] - w->vx, dvy = v->vy[p] - w->vy;
  return (dvx * sx + dvy * sy - v->spin[p] * lever) * dt;
}

// Energy a shear spring loses when its contact opens with F_s != 0 (§10): the work of the
// last step's half-kick (the spring force falls from F_s to 0), and for a linear spring its
// strain 1/2 F_s^2/k_s, which the state form booked; a Hertz spring has only its work.
inline double releasedShearEnergy(bool hertz, double fs, double ks, double dUs) {
  double work = shearWork(fs, 0.0, dUs);
  double withStrain = work + 0.5 * fs * fs / ks;
  return hertz || !(ks > 0.0) ? work : withStrain;
}

// The strain energy of a touching contact carrying fn, fs (the ledger's). Mindlin's k_s
// follows F_n^(1/3), so its shear spring has no strain energy to book: its work goes to slip
// (docs/physics.md, energy ledger). A linear contact's slip is the Coulomb slip work, which
// the caller has.
// Every quotient is taken and then selected, so the pair block needs no branch.
inline double contactStrain(bool hertz, double fn, double fs, double U, double kn, double ks) {
  double normal = 0.5 * fn * fn / kn, shear = 0.5 * fs * fs / ks;
  double strain = kn > 0.0 ? normal : 0.0;
  double withShear = strain + shear;
  strain = ks > 0.0 ? withShear : strain;
  return hertz ? 0.4 * fn * U : strain;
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
// Both compares are made (&, not &&): a compare the compilers would have to speculate is a
// branch to them, which keeps the pair block from vectorising.
inline bool runawayOverlap(double overlap, double closing, double rMin) {
  bool deep = overlap > kDeepOverlapRatio * rMin, fast = closing > kFastClosingRatio * rMin;
  return deep & fast;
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

// The geometry, kinematics and contact law of kPairBlock consecutive pairs, computed ahead of
// their bonds in a loop without branches that the compilers vectorise: the square roots, the
// division and the force law no longer wait behind the previous pair's branches. Every slot
// computes every case and selects (not-touching pairs too: a NaN Hertz scale where U < 0 is
// selected away), with each pair's operations in the scalar order, so the bits are those of a
// pair-by-pair loop. What an unbonded pair writes is complete here; bonded pairs and the rare
// events (a runaway overlap, an opened contact that still had shear force) are left to the
// scalar pass.
constexpr uint32_t kPairBlock = 16;

struct PairBlock {
  double nx[kPairBlock], ny[kPairBlock], U[kPairBlock];
  double dU[kPairBlock], dUs[kPairBlock]; // closing and shear displacement over the step
  double dTheta[kPairBlock]; // relative rotation over the step, for an elastic bond
  double leverA[kPairBlock], leverB[kPairBlock], mu[kPairBlock];
  // The law at U whatever the bond (a contact bond's input): F_n, k_s and the trial F_s.
  double lawFn[kPairBlock], lawKs[kPairBlock], fsTrial[kPairBlock];
  // The contact without a contact bond: forces (0 where U <= 0) and ledger terms.
  double fn[kPairBlock], fs[kPairBlock], strain[kPairBlock], slip[kPairBlock];
  uint64_t apart[kPairBlock];   // d >= R_A + R_B
  uint64_t runaway[kPairBlock]; // runawayOverlap
  uint64_t opened[kPairBlock];  // apart with shear history, the ledger on
};

// What an unbonded pair of the block writes (filled without bonds only): zeros where it does
// not touch (d >= R_A + R_B), and the ledger terms to add (-0.0, which adds nothing, where it
// does not touch). An object of its own, not more PairBlock fields: clang's alias analysis
// stops following the uses of a stack object after about 100 (capture tracking), and with
// these fields in it the block's stores to PairBlock "may alias" the particle arrays, whose
// gathered loads the vectoriser cannot bound ("cannot identify array bounds").
struct UnbondedOutputs {
  double fs[kPairBlock], fx[kPairBlock], fy[kPairBlock], mb[kPairBlock], ma[kPairBlock];
  double addStrain[kPairBlock], addSlip[kPairBlock];
};

// The pair arrays the block reads, from its first pair on: the list's own where the block is
// full, so they are vector loads (a clamped index made them gathers), else a copy in which
// the slots past the chunk's last pair repeat it, so the loop keeps its fixed trip count
// (those slots are never read).
struct BlockPairs {
  const uint32_t *i, *j;
  const double *fs;
};

struct BlockPairsTail {
  uint32_t i[kPairBlock], j[kPairBlock];
  double fs[kPairBlock];
};

inline BlockPairs blockPairs(const KernelView *v, uint32_t k0, uint32_t kEnd,
                             BlockPairsTail &tail) {
  if (kEnd - k0 >= kPairBlock)
    return {v->pairI + k0, v->pairJ + k0, v->pairFs + k0};
  for (uint32_t t = 0; t < kPairBlock; ++t) {
    uint32_t k = k0 + t < kEnd ? k0 + t : kEnd - 1;
    tail.i[t] = v->pairI[k];
    tail.j[t] = v->pairJ[k];
    tail.fs[t] = v->pairFs[k];
  }
  return {tail.i, tail.j, tail.fs};
}

// The geometry, kinematics and contact law of pair A = i, B = j (read through a, b) with
// shear history fsOld, without branches (every case computed and selected), in the
// operations of a pair-by-pair loop: what pairBlock and the sliced pass compute for each of
// their lanes. kUniformHertz: one Hertz material for all (the config's), so the material is
// constant and the linear law absent; otherwise hertzPair says which law the pair takes.
struct PairLaw {
  double nx, ny, U, dU, dUs, dTheta, leverA, leverB, mu;
  double lawFn, lawKs, fsTrial;          // the law at U whatever the bond (a contact bond's input)
  double fn, fs, strain, slip;           // without a contact bond: 0 where U <= 0, ledger terms
  bool apart, runaway, opened;
};

template <bool kUniformHertz, class BodyA, class BodyB>
__attribute__((always_inline)) inline PairLaw pairLaw(const KernelConfig *cfg,
                                                      const KernelView *v,
                                                      const UniformHertz &uh, uint32_t i,
                                                      uint32_t j, const BodyA &a,
                                                      const BodyB &b, const double &fsOld,
                                                      bool hertzPair) {
  const bool ledgerOn = (cfg->features & VBOX_FEAT_LEDGER) != 0;
  PairLaw L;
  double rA = a.r(), rB = b.r();
  double dx = b.x() - a.x(), dy = b.y() - a.y();
  double d2 = dx * dx + dy * dy;
  double d = sqrt(d2), rSum = rA + rB;
  // One division gives both 1/d and 1/(RA + RB) (for the Hertz radius R~).
  double inv = 1.0 / (d * rSum);
  double invD = rSum * inv;
  double nx = dx * invD, ny = dy * invD;
  double U = rSum - d;
  double leverA = rA - 0.5 * U, leverB = rB - 0.5 * U;
  double vn = (b.vx() - a.vx()) * nx + (b.vy() - a.vy()) * ny;
  double dU = -vn * cfg->dt;
  double dUs = pairShearStep(a, b, -ny, nx, leverA, leverB, cfg->dt);

  Material mA = kUniformHertz ? uniformMaterial(cfg) : materialOf(cfg, v, i);
  Material mB = kUniformHertz ? uniformMaterial(cfg) : materialOf(cfg, v, j);
  bool hertz = kUniformHertz || hertzPair;
  double mu = smaller(mA.fric, mB.fric);
  double kn = seriesStiffness(mA.kn, mB.kn), ksLinear = seriesStiffness(mA.ks, mB.ks);
  // Both laws are computed and one selected (no branch; absent features fold away).
  HertzCoefficients h = uh.ballBall;
  if (!kUniformHertz && !(cfg->features & VBOX_FEAT_UNIFORM_MATERIAL))
    h = hertzCoefficients(0.5 * (mA.shear + mB.shear), 0.5 * (mA.poiss + mB.poiss));
  ContactStiffness cHertz = {0.0, 0.0};
  if (kUniformHertz || (cfg->features & VBOX_FEAT_HERTZ))
    cHertz = hertzMindlin(h, hertzRadiusBallBall(rA, rB, d * inv), U);
  ContactStiffness cLinear = linearSpring(kn, ksLinear, U);
  ContactStiffness c = {hertz ? cHertz.fn : cLinear.fn, hertz ? cHertz.ks : cLinear.ks};
  double fsTrial = shearIncrement(fsOld, c.ks, dUs);
  double limit = mu * c.fn;
  double fsSlid = coulombLimit(fsTrial, limit);
  // Every term is computed and then selected: a computed arm of a select would be a branch
  // to the compilers (they do not speculate floating-point operations).
  double slipLinear = coulombSlipWork(fsOld, fsSlid, c.ks, dUs);
  slipLinear = fabs(fsTrial) <= limit ? 0.0 : slipLinear;
  double strainTouching = contactStrain(hertz, c.fn, fsSlid, U, kn, c.ks);
  double workTouching = shearWork(fsOld, fsSlid, dUs);
  double slipOpened = releasedShearEnergy(hertz, fsOld, ksLinear, dUs);
  strainTouching = ledgerOn ? strainTouching : 0.0;
  workTouching = ledgerOn ? workTouching : 0.0;
  slipOpened = ledgerOn && fsOld != 0.0 ? slipOpened : 0.0;
  bool contact = U > 0.0;
  L.fn = contact ? c.fn : 0.0;
  L.fs = contact ? fsSlid : 0.0;
  L.strain = contact ? strainTouching : 0.0;
  L.slip = contact ? (hertz ? workTouching : slipLinear) : slipOpened;

  L.apart = d2 >= rSum * rSum;
  L.nx = nx;
  L.ny = ny;
  L.U = U;
  L.dU = dU;
  L.dUs = dUs;
  L.dTheta = (b.spin() - a.spin()) * cfg->dt;
  L.leverA = leverA;
  L.leverB = leverB;
  L.mu = mu;
  L.lawFn = c.fn;
  L.lawKs = c.ks;
  L.fsTrial = fsTrial;
  L.runaway = runawayOverlap(U, dU, smaller(rA, rB));
  L.opened = L.apart && ledgerOn && fsOld != 0.0;
  return L;
}

// A pair's forces in the world frame from its normal force fn (along n, from A to B) and
// shear force fs (along s = (-ny, nx)): the force on B (fx, fy; A takes minus it) and the
// moments on B and A from the shear force at their levers and the bond's moment.
struct PairWorldForce {
  double fx, fy, mb, ma;
};

inline PairWorldForce pairWorldForce(double fn, double fs, double nx, double ny, double leverA,
                                     double leverB, double bondMoment) {
  return {fn * nx + fs * -ny, fn * ny + fs * nx, -leverB * fs + bondMoment,
          -leverA * fs - bondMoment};
}

// Pairs k0 .. k0 + kPairBlock - 1, read through pr (blockPairs), by pairLaw. kOutputs: the
// block also fills an unbonded pair's outputs, for the scalar pass to store as they are;
// without it the scalar pass builds every pair's outputs from the law (pairForceWithBonds).
// pairRows chooses.
template <bool kUniformHertz, bool kOutputs>
__attribute__((always_inline)) inline void pairBlock(const KernelConfig *cfg,
                                                     const KernelView *v,
                                                     const UniformHertz &uh, BlockPairs pr,
                                                     PairBlock &p, UnbondedOutputs &out) {
  // Only what the scalar pass reads is stored: without bonds the flags (the outputs are in
  // out), with bonds also the frame, the increments and the law, and a contact bond's inputs
  // only in a scene with contact bonds. The compilers keep a store nobody reads: they cannot
  // tell that the pass's loads of other fields never read it.
  const bool contactBondInputs = !kOutputs && (cfg->features & VBOX_FEAT_CONTACT_BONDS) != 0;
  // Which law each pair takes, widened to 64 bits first: a byte in the loop below would make
  // g++ pick 32 pairs per vector iteration and give up.
  uint64_t hertzPair[kPairBlock];
  if (!kUniformHertz)
    for (uint32_t t = 0; t < kPairBlock; ++t)
      hertzPair[t] =
          useHertz(cfg, materialOf(cfg, v, pr.i[t]).model, materialOf(cfg, v, pr.j[t]).model);
  // Two vectors of pairs per iteration, as g++ does: their latency chains (gathers, square
  // root, division) overlap. The bitcode's loops carry llvm.loop.unroll.disable (from
  // -fno-unroll-loops, EmbedBitcode.cmake), which also stops clang's vectoriser from
  // interleaving them; an explicit count overrides it.
#if defined(__clang__)
#pragma clang loop interleave_count(2)
#endif
  for (uint32_t t = 0; t < kPairBlock; ++t) {
    const uint32_t i = pr.i[t], j = pr.j[t];
    const PairLaw L = pairLaw<kUniformHertz>(cfg, v, uh, i, j, ViewBody{v, i}, ViewBody{v, j},
                                             pr.fs[t], kUniformHertz || hertzPair[t] != 0);
    const PairWorldForce f = pairWorldForce(L.fn, L.fs, L.nx, L.ny, L.leverA, L.leverB, 0.0);
    if (!kOutputs) {
      p.nx[t] = L.nx;
      p.ny[t] = L.ny;
      p.dU[t] = L.dU;
      p.dUs[t] = L.dUs;
      p.dTheta[t] = L.dTheta;
      p.leverA[t] = L.leverA;
      p.leverB[t] = L.leverB;
      p.fn[t] = L.fn;
      p.fs[t] = L.fs;
      p.strain[t] = L.strain;
      p.slip[t] = L.slip;
    }
    if (contactBondInputs) {
      p.U[t] = L.U;
      p.mu[t] = L.mu;
      p.lawFn[t] = L.lawFn;
      p.lawKs[t] = L.lawKs;
      p.fsTrial[t] = L.fsTrial;
    }
    if (kOutputs) {
      out.fs[t] = L.apart ? 0.0 : L.fs;
      out.fx[t] = L.apart ? 0.0 : f.fx;
      out.fy[t] = L.apart ? 0.0 : f.fy;
      out.mb[t] = L.apart ? 0.0 : f.mb;
      out.ma[t] = L.apart ? 0.0 : f.ma;
      out.addStrain[t] = L.apart ? -0.0 : L.strain;
      out.addSlip[t] = L.apart ? -0.0 : L.slip;
    }
    p.apart[t] = L.apart;
    p.runaway[t] = L.runaway;
    p.opened[t] = L.opened;
  }
}

// The energy an unbonded pair's shear spring releases when it opened within the step: d
// exceeds R_A + R_B by at most the step's separation, so the contact frame at d = R_A + R_B
// (levers R_A, R_B) serves without a square root.
inline double openedPairRelease(const KernelConfig *cfg, const KernelView *v, uint64_t i,
                                uint32_t j, double fsOld) {
  double rA = v->radius[i], rB = v->radius[j];
  double dx = v->x[j] - v->x[i], dy = v->y[j] - v->y[i];
  double inv = 1.0 / (rA + rB);
  double dUs = pairShearStep(ViewBody{v, i}, ViewBody{v, j}, -dy * inv, dx * inv, rA, rB, cfg->dt);
  Material mA = materialOf(cfg, v, i), mB = materialOf(cfg, v, j);
  return releasedShearEnergy(useHertz(cfg, mA.model, mB.model), fsOld,
                             seriesStiffness(mA.ks, mB.ks), dUs);
}

// Body B's side of pair k into its record.
inline void storePairForce(KernelView *v, uint32_t k, double fx, double fy, double mb) {
  v->pairB[k].fx = fx;
  v->pairB[k].fy = fy;
  v->pairB[k].mb = mb;
}

// Unbonded pair k of row i, slot t of its block: the block's outputs, and the rare events (a
// runaway overlap, an opened contact that still had shear force).
inline OwnSide unbondedPairForce(const KernelConfig *cfg, KernelView *v, uint64_t chunk,
                                 uint64_t i, uint32_t k, const PairBlock &p,
                                 const UnbondedOutputs &out, uint32_t t, Sums &sums) {
  if (p.runaway[t] | p.opened[t]) {
    if (p.opened[t])
      sums.slip += openedPairRelease(cfg, v, i, v->pairJ[k], v->pairFs[k]);
    else if (!p.apart[t])
      flagStatus(v, chunk, VBOX_GUARD_OVERLAP, i);
  }
  v->pairFs[k] = out.fs[t];
  storePairForce(v, k, out.fx[t], out.fy[t], out.mb[t]);
  sums.contactStrain += out.addStrain[t];
  sums.slip += out.addSlip[t];
  return {out.fx[t], out.fy[t], out.ma[t]};
}

// The pair loop meets the bonds in table order (BondTable is sorted by (a, b), the pair
// order), so the record kBondsAhead bonds on is the one a few pairs later: asking for it hides
// the latency the hardware prefetcher leaves on this stream (docs/performance.md, "Bond
// records fetched ahead", "Bond parameters shared"; a 32-byte record is half a line, so the
// bonds in a row ask for every line). Where every bond has parameters of its own
// (bondParamsByBond) they are a second stream in the same order, 80 bytes a bond: both of the
// lines kParamsAhead records on (16 was slower there). A prefetch past the end is only a hint:
// it never faults.
constexpr uintptr_t kBondsAhead = 16, kParamsAhead = 8;

inline void prefetchBondsAhead(const KernelView *v, const vbox_bond *bond,
                               const vbox_bond_params *law) {
  __builtin_prefetch((const void *)(bond + kBondsAhead));
  if (v->bondParamsByBond) {
    __builtin_prefetch((const void *)(law + kParamsAhead));
    __builtin_prefetch((const char *)(law + kParamsAhead) + 64);
  }
}

// Bond k's parameters: with one record per bond the k-th, so that their loads need not wait
// for bond k's record.
inline const vbox_bond_params *bondParamsOf(const KernelView *v, const vbox_bond *bond) {
  uint64_t k = v->bondParamsByBond ? (uint64_t)(bond - v->bonds) : bond->params;
  return v->bondParams + k;
}

// Pair k of row i (A = i, B = j; n from A to B, s = (-n_y, n_x), §3.1, §3.3-§3.4), slot t of
// its block, with its intact bond or none, where the block has not filled the outputs: a
// contact bond replaces the Coulomb rules (§7), an elastic bond adds its forces to the
// contact's (§8). Inlined so that the chunk's sums stay in registers.
__attribute__((always_inline)) inline OwnSide pairForceWithBonds(const KernelConfig *cfg,
                                                                 KernelView *v, uint64_t chunk,
                                                                 uint64_t i, uint32_t k,
                                                                 const PairBlock &p, uint32_t t,
                                                                 vbox_bond *bond, Sums &sums) {
  const vbox_bond_params *law = bond ? bondParamsOf(v, bond) : 0;
  if (bond)
    prefetchBondsAhead(v, bond, law);
  if (!bond && p.apart[t]) {
    if (p.opened[t])
      sums.slip += openedPairRelease(cfg, v, i, v->pairJ[k], v->pairFs[k]);
    v->pairFs[k] = 0.0;
    storePairForce(v, k, 0.0, 0.0, 0.0);
    return {0.0, 0.0, 0.0};
  }
  if (p.runaway[t])
    flagStatus(v, chunk, VBOX_GUARD_OVERLAP, i);
  double fn = p.fn[t], fs = p.fs[t], strain = p.strain[t], slip = p.slip[t];
  if (bond && law->kind == VBOX_BOND_CONTACT) {
    Material mA = materialOf(cfg, v, i), mB = materialOf(cfg, v, v->pairJ[k]);
    bool hertz = useHertz(cfg, mA.model, mB.model);
    double kn = seriesStiffness(mA.kn, mB.kn), ks = p.lawKs[t];
    double fsTrial = p.fsTrial[t];
    ContactBondResult r = contactBond(p.lawFn[t], fsTrial, law->fnc, law->fsc, p.mu[t]);
    fn = r.fn;
    fs = r.fs;
    strain = 0.0;
    slip = 0.0;
    if (r.broken) {
      bond->broken = 1u;
      sums.bondsBroken += 1.0;
      if (cfg->features & VBOX_FEAT_LEDGER) {
        sums.bondBreak += contactStrain(false, p.lawFn[t], fsTrial, 0.0, kn, ks) -
                          contactStrain(false, fn, fs, 0.0, kn, ks);
      }
    }
    if (cfg->features & VBOX_FEAT_LEDGER) {
      strain = contactStrain(hertz, fn, fs, p.U[t], kn, ks);
      if (hertz)
        slip = shearWork(v->pairFs[k], fs, p.dUs[t]);
    }
  }
  v->pairFs[k] = fs;

  double bondMoment = 0.0;
  if ((cfg->features & VBOX_FEAT_ELASTIC_BONDS) && bond && law->kind == VBOX_BOND_ELASTIC) {
    // The forces before the step, whose strain a break releases: the strain is taken only
    // then (the copy's unused fields fold away).
    const vbox_bond before = *bond;
    if (elasticBondStep(bond, law, p.dU[t], p.dUs[t], p.dTheta[t])) {
      sums.bondsBroken += 1.0;
      sums.bondBreak +=
          (cfg->features & VBOX_FEAT_LEDGER) ? elasticBondStrain(&before, law) : 0.0;
    } else {
      fn += bond->fn;
      fs += bond->fs;
      bondMoment = bond->m;
      if (cfg->features & VBOX_FEAT_LEDGER)
        sums.bondStrain += elasticBondStrain(bond, law);
    }
  }
  sums.contactStrain += strain;
  sums.slip += slip;

  const PairWorldForce f =
      pairWorldForce(fn, fs, p.nx[t], p.ny[t], p.leverA[t], p.leverB[t], bondMoment);
  storePairForce(v, k, f.fx, f.fy, f.mb);
  return {f.fx, f.fy, f.ma};
}

// Every pair of the chunk in one flat loop (pair k belongs to row pairI[k]): a loop per row of
// 1-6 pairs would end at unpredictable places. The row sums ride along as one segmented sum,
// restarted from 0 after each row's last pair without a branch. Without bonds the unbonded
// outputs come from the block (no branch on touching); with bonds (in a bonded pack most
// pairs have one) filling them cost the push more than it saved. In the reference build (g++)
// each instance is a function of its own: inlined into the entry with the other three it lost
// about 10 % to register pressure. It takes its own copies of the config and the view (the
// stores through the arrays cannot alias them, so the array bases stay loop-invariant, which
// the block's gathers need); its sums stay in registers and are written to out once. In the
// bitcode (clang) it is inlined, so that the compiler's constant config folds into it and
// leaves one instance.
#if defined(__clang__)
#define VBOX_PAIR_ROWS_LINKAGE __attribute__((always_inline)) inline
#else
#define VBOX_PAIR_ROWS_LINKAGE __attribute__((noinline))
#endif
template <bool kUniformHertz, bool kBonds>
VBOX_PAIR_ROWS_LINKAGE void pairRows(const KernelConfig *config, KernelView *view,
                                        const UniformHertz &uh, uint64_t chunk,
                                        uint64_t begin, uint64_t end, Sums &out) {
  const KernelConfig local = *config;
  KernelView localView = *view;
  const KernelConfig *cfg = &local;
  KernelView *v = &localView;
  constexpr bool kOutputs = !kBonds;
  Sums sums;
  double fx = 0.0, fy = 0.0, m = 0.0;
  PairBlock p;
  UnbondedOutputs unbonded;
  BlockPairsTail tail;
  const uint32_t kEnd = v->pairOffset[end];
  for (uint32_t k0 = v->pairOffset[begin]; k0 < kEnd; k0 += kPairBlock) {
    pairBlock<kUniformHertz, kOutputs>(cfg, v, uh, blockPairs(v, k0, kEnd, tail), p, unbonded);
    const uint32_t tEnd = kEnd - k0 < kPairBlock ? kEnd - k0 : kPairBlock;
    for (uint32_t t = 0; t < tEnd; ++t) {
      uint32_t k = k0 + t, i = v->pairI[k];
      OwnSide own;
      if (kOutputs) {
        own = unbondedPairForce(cfg, v, chunk, i, k, p, unbonded, t, sums);
      } else {
        vbox_bond *bond = 0;
        if (kBonds) {
          int32_t b = v->pairBond[k];
          bond = b >= 0 && !v->bonds[b].broken ? v->bonds + b : 0;
        }
        own = pairForceWithBonds(cfg, v, chunk, i, k, p, t, bond, sums);
      }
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
  out = sums;
}

// The sliced pass (vbox_kernel_view.sliceStart; docs/performance.md "The sliced pair list in
// the engine"): a uniform Hertz material whose intact bonds are all elastic. A column of a
// slice is one pair of each of its VBOX_SLICE_LANES rows, so the whole pair, bond step,
// outputs and row sums included, is a loop over lanes without a carried sum, which the
// compilers vectorise: the lane's law (pairLaw: its row is body A, the column's partner
// body B), the bond step and the outputs by selects, and each lane's pair added to its row's
// sum, all in one loop (pairLaw's results stay in registers). The rare events (an opened
// unbonded contact that still had shear force, a runaway overlap, a bond that broke and the
// strain it released) go to a scalar pass of the columns that have one. Each pair gets the
// operations of pairForceWithBonds in their order, so the same bits; only the ledger's sums
// run per lane, added in lane order at the end.

// One column's results, in arrays of their own (UnbondedOutputs says why), which a loop of
// their own stores: stores through the view's pointers in the loop with the gathers would
// make the vectorisers prove that they never alias the particle arrays (they cannot).
constexpr uint32_t kSliceLanes = VBOX_SLICE_LANES;

struct SliceColumn {
  double fs[kSliceLanes], fx[kSliceLanes], fy[kSliceLanes], mb[kSliceLanes];
  double bondFn[kSliceLanes], bondFs[kSliceLanes], bondM[kSliceLanes];
};

// Each lane's bond after the step (1 intact), and its rare events as bits of one word, so
// that the test for any in the column is one OR over the lanes.
enum : uint64_t { kSliceOpened = 1u, kSliceRunaway = 2u, kSliceBroke = 4u };

struct SliceColumnFlags {
  uint64_t intact[kSliceLanes], events[kSliceLanes];
};

// A world with at most kFewBondLaws parameter records (one radius gives one, two radii three:
// push_10k's radius pairs 60-60, 60-80 and 80-80 m) gives each lane its bond's law by selects
// from the records' fields, held for the whole chunk, instead of loads through its index: the
// vectorisers load indexed fields lane by lane, 9 scalar loads and inserts a lane, where the
// selects take two per field (docs/performance.md, "The bond laws picked by selects").
constexpr uint32_t kFewBondLaws = 3;

struct FewBondLaws {
  double fnLimit[kFewBondLaws], fsLimit[kFewBondLaws], bendArm[kFewBondLaws];
  double knA[kFewBondLaws], ksA[kFewBondLaws], knI[kFewBondLaws];
  double cn[kFewBondLaws], cs[kFewBondLaws], cb[kFewBondLaws];
};

inline bool fewBondLaws(const KernelView *v) {
  return v->bondParamCount - 1u < kFewBondLaws; // 1 to kFewBondLaws records
}

// Record r of the table, the last one where r is past its end; constant r only, so that the
// fields stay values in registers (a loop here would keep them in memory).
inline void holdBondLaw(FewBondLaws &t, uint32_t r, const KernelView *v) {
  const vbox_bond_params &p = v->bondParams[r < v->bondParamCount ? r : v->bondParamCount - 1u];
  t.fnLimit[r] = p.fnLimit;
  t.fsLimit[r] = p.fsLimit;
  t.bendArm[r] = p.bendArm;
  t.knA[r] = p.knA;
  t.ksA[r] = p.ksA;
  t.knI[r] = p.knI;
  t.cn[r] = p.cn;
  t.cs[r] = p.cs;
  t.cb[r] = p.cb;
}

inline FewBondLaws heldBondLaws(const KernelView *v) {
  static_assert(kFewBondLaws == 3, "pickField selects among three records");
  FewBondLaws t;
  holdBondLaw(t, 0, v);
  holdBondLaw(t, 1, v);
  holdBondLaw(t, 2, v);
  return t;
}

// The selects are of values: a ?: of two array elements is an lvalue, whose one load from a
// selected address would be a gather (from the held table) per field and lane.
inline double pickField(uint32_t r, const double (&field)[kFewBondLaws]) {
  const double f0 = field[0], f1 = field[1], f2 = field[2];
  const double low = (r & 1u) ? f1 : f0;
  return (r & 2u) ? f2 : low;
}

inline vbox_bond_params pickBondLaw(const FewBondLaws &t, uint32_t r) {
  vbox_bond_params p;
  p.kind = VBOX_BOND_ELASTIC;
  p.reserved = 0u;
  p.fnLimit = pickField(r, t.fnLimit);
  p.fsLimit = pickField(r, t.fsLimit);
  p.bendArm = pickField(r, t.bendArm);
  p.knA = pickField(r, t.knA);
  p.ksA = pickField(r, t.ksA);
  p.knI = pickField(r, t.knI);
  p.cn = pickField(r, t.cn);
  p.cs = pickField(r, t.cs);
  p.cb = pickField(r, t.cb);
  return p;
}

template <bool kFewLaws>
VBOX_PAIR_ROWS_LINKAGE void slicedRows(const KernelConfig *config, KernelView *view,
                                       const UniformHertz &uh, uint64_t chunk, uint64_t begin,
                                       uint64_t end, Sums &out) {
  const KernelConfig local = *config;
  KernelView localView = *view;
  const KernelConfig *cfg = &local;
  KernelView *v = &localView;
  constexpr uint32_t C = kSliceLanes;
  const bool ledgerOn = (cfg->features & VBOX_FEAT_LEDGER) != 0;
  double laneStrain[C], laneSlip[C], laneBondStrain[C], laneBreak[C], laneBroken[C];
  for (uint32_t l = 0; l < C; ++l) {
    laneStrain[l] = 0.0;
    laneSlip[l] = 0.0;
    laneBondStrain[l] = 0.0;
    laneBreak[l] = 0.0;
    laneBroken[l] = 0.0;
  }
  FewBondLaws laws;
  if (kFewLaws)
    laws = heldBondLaws(v);
  SliceColumn col;
  SliceColumnFlags flags;
  double colFsOld[C];
  const uint64_t g = cfg->chunkSize;
  const uint32_t sBegin = v->granuleSlice[begin / g], sEnd = v->granuleSlice[(end + g - 1) / g];
  for (uint32_t sl = sBegin; sl < sEnd; ++sl) {
    const uint32_t *rows = v->sliceRows + (uint64_t)sl * C;
    const uint32_t *len = v->sliceRowLen + (uint64_t)sl * C;
    double ax[C], ay[C], avx[C], avy[C], aspin[C], ar[C];
    double sumFx[C], sumFy[C], sumM[C];
    for (uint32_t l = 0; l < C; ++l) {
      const uint32_t i = rows[l];
      ax[l] = v->x[i];
      ay[l] = v->y[i];
      avx[l] = v->vx[i];
      avy[l] = v->vy[i];
      aspin[l] = v->spin[i];
      ar[l] = v->radius[i];
      sumFx[l] = 0.0;
      sumFy[l] = 0.0;
      sumM[l] = 0.0;
    }
    const uint32_t q0 = v->sliceStart[sl], width = (v->sliceStart[sl + 1] - q0) / C;
    for (uint32_t c = 0; c < width; ++c) {
      // The column's slots through pointers at its first: with an index qc + l (32 bits,
      // which may wrap) the vectorisers could not tell that the lanes' slots are consecutive.
      const uint64_t qc = q0 + (uint64_t)c * C;
      const uint32_t *colJ = v->slotJ + qc;
      double *colFs = v->pairFs + qc;
      vbox_pair_force *colB = v->pairB + qc;
      uint64_t *colIntact = v->slotBondIntact + qc;
      double *colBondFn = v->slotBondFn + qc, *colBondFs = v->slotBondFs + qc;
      double *colBondM = v->slotBondM + qc;
      const uint32_t *colParams = v->slotBondParams + qc;
#if defined(__clang__)
#pragma clang loop vectorize(enable) vectorize_width(8) interleave_count(2)
#endif
      for (uint32_t l = 0; l < C; ++l) {
        // Picked field by field (values), or through a pointer, not a copy: a copied record
        // is a stack object per lane, which the vectoriser assembles lane by lane.
        vbox_bond_params picked;
        if (kFewLaws)
          picked = pickBondLaw(laws, colParams[l]);
        const vbox_bond_params *law = kFewLaws ? &picked : v->bondParams + colParams[l];
        const bool valid = c < len[l];
        const double fsOld = colFs[l];
        const uint32_t j = colJ[l];
        const LoadedBody a = {ax[l], ay[l], avx[l], avy[l], aspin[l], ar[l]};
        const PairLaw p = pairLaw<true>(cfg, v, uh, rows[l], j, a, ViewBody{v, j}, fsOld, true);
        const bool bonded = colIntact[l] != 0;
        const vbox_bond before = {0u, 0u, colBondFn[l], colBondFs[l], colBondM[l]};
        const vbox_bond after = elasticBondAdvanced(&before, law, p.dU, p.dUs, p.dTheta);
        const bool breaks = elasticBondBreaks(&after, law);
        const bool broke = bonded & breaks, keep = bonded & !breaks;
        // A slot without an intact bond holds zeros (PairSlices::load), as a broken bond
        // does; selectBits for the reason given at the sums below.
        col.bondFn[l] = selectBits(keep, after.fn, 0.0);
        col.bondFs[l] = selectBits(keep, after.fs, 0.0);
        col.bondM[l] = selectBits(keep, after.m, 0.0);
        flags.intact[l] = keep;
        const double strainAfter = elasticBondStrain(&after, law);
        // Each term is added, -0.0 where there is none (which leaves any sum as it is), and
        // chosen by selectBits: a select the compilers see would become a select of the old
        // sum, a conditional store to the vectorisers (scalarised lane by lane).
        laneBondStrain[l] += selectBits(keep && ledgerOn, strainAfter, -0.0);
        laneBroken[l] += selectBits(broke, 1.0, -0.0);
        const double fn = keep ? p.fn + after.fn : p.fn;
        const double fs = keep ? p.fs + after.fs : p.fs;
        const double bondMoment = keep ? after.m : 0.0;
        const bool unbondedApart = !bonded & p.apart;
        const PairWorldForce f = pairWorldForce(fn, fs, p.nx, p.ny, p.leverA, p.leverB, bondMoment);
        const double fx = unbondedApart ? 0.0 : f.fx;
        const double fy = unbondedApart ? 0.0 : f.fy;
        const double mb = unbondedApart ? 0.0 : f.mb;
        const double ma = unbondedApart ? 0.0 : f.ma;
        col.fs[l] = unbondedApart ? 0.0 : p.fs;
        col.fx[l] = fx;
        col.fy[l] = fy;
        col.mb[l] = mb;
        const bool adds = valid & !unbondedApart;
        laneStrain[l] += selectBits(adds, p.strain, -0.0);
        laneSlip[l] += selectBits(adds, p.slip, -0.0);
        // A padded lane subtracts +0.0 (adds -0.0), as above.
        sumFx[l] -= selectBits(valid, fx, 0.0);
        sumFy[l] -= selectBits(valid, fy, 0.0);
        sumM[l] += selectBits(valid, ma, -0.0);
        const bool opened = valid & unbondedApart & p.opened;
        const bool runaway = valid & !unbondedApart & p.runaway;
        flags.events[l] = (opened ? uint64_t{kSliceOpened} : uint64_t{0}) |
                          (runaway ? uint64_t{kSliceRunaway} : uint64_t{0}) |
                          (broke ? uint64_t{kSliceBroke} : uint64_t{0});
        colFsOld[l] = fsOld;
      }
      uint64_t any = 0;
      for (uint32_t l = 0; l < C; ++l)
        any |= flags.events[l];
      if (any)
        for (uint32_t l = 0; l < C; ++l) {
          const uint64_t events = flags.events[l];
          if (!events)
            continue;
          if (events & kSliceOpened)
            laneSlip[l] += openedPairRelease(cfg, v, rows[l], colJ[l], colFsOld[l]);
          if (events & kSliceRunaway)
            flagStatus(v, chunk, VBOX_GUARD_OVERLAP, rows[l]);
          // The strain a break released (the slot's old forces).
          if ((events & kSliceBroke) && ledgerOn) {
            const vbox_bond before = {0u, 0u, colBondFn[l], colBondFs[l], colBondM[l]};
            laneBreak[l] += elasticBondStrain(&before, v->bondParams + colParams[l]);
          }
        }
#if defined(__clang__)
#pragma clang loop vectorize(enable)
#endif
      for (uint32_t l = 0; l < C; ++l) {
        colFs[l] = col.fs[l];
        colB[l].fx = col.fx[l];
        colB[l].fy = col.fy[l];
        colB[l].mb = col.mb[l];
        colBondFn[l] = col.bondFn[l];
        colBondFs[l] = col.bondFs[l];
        colBondM[l] = col.bondM[l];
        colIntact[l] = flags.intact[l];
      }
    }
    for (uint32_t l = 0, real = v->sliceRealRows[sl]; l < real; ++l) {
      v->fx[rows[l]] = sumFx[l];
      v->fy[rows[l]] = sumFy[l];
      v->moment[rows[l]] = sumM[l];
    }
  }
  Sums sums;
  for (uint32_t l = 0; l < C; ++l) {
    sums.contactStrain += laneStrain[l];
    sums.slip += laneSlip[l];
    sums.bondStrain += laneBondStrain[l];
    sums.bondBreak += laneBreak[l];
    sums.bondsBroken += laneBroken[l];
  }
  out = sums;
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
      sums.slip += releasedShearEnergy(useHertz(cfg, m.model, m.model), v->wallFs[e],
                                       seriesStiffness(m.ks, w->ks), dUs);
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
  KernelConfig local = *config;
  // A specialised kernel's feature word is its plan's. Whether the material is uniform after
  // all (a PROP RANGE that covered every particle or none) only the world's word tells; then
  // the uniform instances serve. The unbound material fields are the world's, which are its
  // particles' when they are uniform. For the reference kernels the two words are equal.
  local.features |= view->worldFeatures & VBOX_FEAT_UNIFORM_MATERIAL;
  KernelView localView = *view;
  const KernelConfig *cfg = &local;
  KernelView *v = &localView;
  uint64_t chunk = begin / cfg->chunkSize;
  double *ledger = v->chunkLedger + chunk * VBOX_LEDGER_SLOTS;
  const UniformHertz uh = uniformHertz(cfg);
  // Each particle's own side, in a fixed order: its row as body A, then its walls; the
  // integrate kernel adds the incoming pairs (body B) after it. pairRows writes every row
  // that has pairs (the sum so far at each of its pairs, so the whole row at its last); the
  // rows without pairs are set to 0 here, by masked stores: a fill of every row would write
  // (and fetch) all of the chunk's lines once more.
  for (uint64_t i = begin; i < end; ++i)
    if (v->pairOffset[i] == v->pairOffset[i + 1]) {
      v->fx[i] = 0.0;
      v->fy[i] = 0.0;
      v->moment[i] = 0.0;
    }
  bool allHertz =
      (cfg->features & VBOX_FEAT_UNIFORM_MATERIAL) && useHertz(cfg, cfg->model, cfg->model);
  bool bonds = (cfg->features & (VBOX_FEAT_CONTACT_BONDS | VBOX_FEAT_ELASTIC_BONDS)) != 0;
  Sums sums;
  // The world slices its list only for what the sliced pass covers (World::slicedPassCovers);
  // a kernel without elastic bonds has no sliced pass.
  if ((cfg->features & VBOX_FEAT_ELASTIC_BONDS) && v->granuleSlice && fewBondLaws(v))
    slicedRows<true>(cfg, v, uh, chunk, begin, end, sums);
  else if ((cfg->features & VBOX_FEAT_ELASTIC_BONDS) && v->granuleSlice)
    slicedRows<false>(cfg, v, uh, chunk, begin, end, sums);
  else if (allHertz && bonds)
    pairRows<true, true>(cfg, v, uh, chunk, begin, end, sums);
  else if (allHertz)
    pairRows<true, false>(cfg, v, uh, chunk, begin, end, sums);
  else if (bonds)
    pairRows<false, true>(cfg, v, uh, chunk, begin, end, sums);
  else
    pairRows<false, false>(cfg, v, uh, chunk, begin, end, sums);
  // The chunk's wall entries in one flat loop (entry e belongs to particle wallI[e]): the
  // same entries in the same order as particle by particle, without a visit to each of the
  // particles, most of which touch no wall.
  if (cfg->features & VBOX_FEAT_WALLS)
    for (uint32_t e = v->wallOffset[begin], eEnd = v->wallOffset[end]; e < eEnd; ++e) {
      const uint32_t i = v->wallI[e];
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
